# Few-shot examples put before the real request (src/reasoning/README.md): what a good answer
# looks like. They use a small map of their own so they never leak into a real scene.
- user: |
    Semantic map of the scene "example". The robot is a mobile robot with an arm in hall.
    Places:
    - hall (id hall, room)
    - kitchen (id kitchen, room)
    - bench (id bench, furniture, part of hall)
    - top of the bench (id bench_top, surface, part of bench)
    - cupboard (id cupboard, container, part of kitchen, closed)
    - position 1 of the cupboard (id cupboard_position_1, slot, part of cupboard)
    Objects:
    - white cuboid soap (id soap, cleaning) on position 1 of the cupboard
    - blue cube block (id object_1, cargo) on top of the bench
    - red cube block (id object_2, cargo) on top of the bench

    Request: I need the soap on the bench.
  assistant: |
    1. Go to the kitchen.
    2. Open the cupboard.
    3. Pick up the soap.
    4. Go to the hall.
    5. Place the soap on the top of the bench.
- user: |
    Request: Put the block in the cupboard.
  assistant: |
    QUESTION: Which block do you mean, the blue block (object 1) or the red block (object 2)?
