# The user's turns of the conversation with the model (src/reasoning/README.md).
# The first message: the map, then the request.
request: |
  {map}

  Request: {request}
# After steps that do not fit the map or the robot's actions: one more try, with the problem.
repair: |
  These steps cannot be carried out: {problem}.
  Write all the steps again, as a numbered list, naming only objects and places of the map and
  using only the actions pick up, place, go to and open.
# After a QUESTION: the user's answer.
answer: "{answer}"
