# Answer shapes for the text filter (tests/reasoning_test.cpp): what a model writes, and the
# steps (or the question) the filter must keep.
- id: numbered_with_chatter
  answer: |
    Sure! Here is what the robot should do:
    1. Go to the kitchen.
    2. Pick up the milk.
    Enjoy your drink!
  steps: ["Go to the kitchen.", "Pick up the milk."]
- id: parenthesis_numbers
  answer: |
    1) Grab the coke.
    2) Put it on the desk.
  steps: ["Grab the coke.", "Put it on the desk."]
- id: bold_step_labels
  answer: |
    **Step 1:** Grasp the green block on position 1.
    **Step 2:** Set it down on position 2 of layer 1.
  steps: ["Grasp the green block on position 1.", "Set it down on position 2 of layer 1."]
- id: step_words_and_arrows
  answer: |
    Step one - Pick up object 3.
    Step 2 -> Place it on position 12.
  steps: ["Pick up object 3.", "Place it on position 12."]
- id: bullets_of_all_kinds
  answer: |
    Plan:
    - Pick up the red ball.
    * Place it on layer 2.
    • Go to the table.
  steps: ["Pick up the red ball.", "Place it on layer 2.", "Go to the table."]
- id: brackets_hashes_letters_roman
  answer: |
    [1] Take the candy.
    #2 Put it on the desk.
    a) Grab the nut.
    iv. Place it on the table.
  steps: ["Take the candy.", "Put it on the desk.", "Grab the nut.", "Place it on the table."]
- id: markdown_headers_over_steps
  answer: |
    ## Plan
    ### Step 1
    Grab the juice.
    ### Step 2
    Put it on top of the desk.
  steps: ["Grab the juice.", "Put it on top of the desk."]
- id: bold_in_items_and_explanations_under_them
  answer: |
    1. **Pick up the red cylinder** from position 2.
       This frees position 2 for later.
    2. **Place it on position 1 of layer 3.**
  steps: ["Pick up the red cylinder from position 2.", "Place it on position 1 of layer 3."]
- id: notes_inside_the_list
  answer: |
    1. Pick up the milk.
    2. Note: the milk is cold.
    3. Put it on the desk.
    - Tip: go slowly.
  steps: ["Pick up the milk.", "Put it on the desk."]
- id: code_fence
  answer: |
    ```
    1. Open the fridge.
    2. Take the juice.
    ```
  steps: ["Open the fridge.", "Take the juice."]
- id: correction_with_a_new_list
  answer: |
    1. Pick up the coke.
    2. Put it on the table.
    Wait - instead:
    1. Pick up the coke.
    2. Put it on the desk.
  steps: ["Pick up the coke.", "Put it on the desk."]
- id: correction_in_prose
  answer: |
    First, grab the red ball. Then put it on layer 1.
    Actually, put it on layer 2 instead.
  steps: ["put it on layer 2 instead."]
- id: prose_paragraph
  answer: |
    Looking at the map, the milk is on the bar. First, the robot should go to the kitchen. After that, it should pick up the milk. Finally, it places the milk on the desk.
  steps: ["First, the robot should go to the kitchen.", "After that, it should pick up the milk.", "Finally, it places the milk on the desk."]
- id: prose_with_chatter_that_has_a_verb
  answer: |
    Sure, I can get that for you! Grab the chocolate and put it on the desk. Let me know if you want anything else.
  steps: ["Grab the chocolate and put it on the desk."]
- id: nested_numbering
  answer: |
    1. Blue ball
       1.1 Pick the blue ball up from position 3.
       1.2 Place it on position 2 of layer 1.
  steps: ["Blue ball", "Pick the blue ball up from position 3.", "Place it on position 2 of layer 1."]
- id: markdown_table
  answer: |
    | Step | Action | Notes |
    |------|--------|-------|
    | 1 | Go to the kitchen | |
    | 2 | Pick up the tea | on the bar |
  steps: ["Go to the kitchen", "Pick up the tea on the bar"]
- id: quoted_answer
  answer: |
    > 1. Pick up object 1.
    > 2. Place it on position 12.
  steps: ["Pick up object 1.", "Place it on position 12."]
- id: blank_lines_between_items
  answer: |
    1. Pick up the bread.

    2. Put it on the desk.
  steps: ["Pick up the bread.", "Put it on the desk."]
- id: question_marker
  answer: |
    QUESTION: Which block do you mean, the red one or the blue one?
  question: "Which block do you mean, the red one or the blue one?"
- id: question_in_prose
  answer: |
    I'm not sure what you would like. Do you mean the cookie or the box of cookies?
  question: "Do you mean the cookie or the box of cookies?"
- id: only_chatter
  answer: |
    Hello! I am happy to help. Would you like me to do anything?
  steps: []
- id: colon_after_number_and_italics
  answer: |
    1: *Pick up* the nut.
    2: Put it on the *table*.
  steps: ["Pick up the nut.", "Put it on the table."]
- id: numbers_in_prose_are_no_markers
  answer: |
    3.5 kg is too heavy, so the robot should take the candy instead. I'll put it on the desk.
  steps: ["3.5 kg is too heavy, so the robot should take the candy instead.", "I'll put it on the desk."]
- id: think_block_of_a_reasoning_model
  answer: |
    <think>
    The user wants the milk. Pick up the milk, then go to the desk? Or the table.
    </think>
    1. Pick up the milk.
    2. Place it on the desk.
  steps: ["Pick up the milk.", "Place it on the desk."]
- id: reasoning_paragraph_before_the_list
  answer: |
    Reasoning: the milk stands on the bar, so the robot should pick it up there.
    1. Go to the bar.
    2. Pick up the milk.
  steps: ["Go to the bar.", "Pick up the milk."]
- id: json_array_of_steps
  answer: |
    ```json
    ["Go to the bar.", "Pick up the milk."]
    ```
  steps: ["Go to the bar.", "Pick up the milk."]
