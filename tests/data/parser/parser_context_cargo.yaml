# Development lists for issue 14 (written by the project, in the shapes the issue names; never a
# measure of text the parser has not seen — set F in data/eval/ is that).
scene: scenes/cargo_sorting.xml
lists:
  - id: ctx_cargo_01_id_in_brackets
    steps: |
      1. Pick up the block (object 4).
      2. Place it on position 1 of layer 3.
    goals: ["On(object_4, position_31)"]
  - id: ctx_cargo_02_id_inline_underscore
    steps: |
      1. Grab the cylinder (object_6) from layer 2.
      2. Put it down on position 3 of layer 2.
    goals: ["On(object_6, position_23)"]
  - id: ctx_cargo_03_ordinal_place
    steps: |
      1. Pick up the green block.
      2. Place it on the fourth position of layer 3.
    goals: ["On(object_1, position_34)"]
  - id: ctx_cargo_04_go_to_on_a_fixed_arm
    steps: |
      1. Go to the table.
      2. Pick up the green block.
      3. Place it on position 4 of layer 1.
    goals: ["On(object_1, position_14)"]
  - id: ctx_cargo_05_move_from_to
    steps: |
      1. Move the green block from position 1 to position 5 of layer 2.
    goals: ["On(object_1, position_25)"]
  - id: ctx_cargo_06_correction_inline
    steps: |
      1. Pick up the green block.
      2. Place it on position 2 of layer 1. Wait - that spot may be taken. Instead: place it on position 3 of layer 1.
    goals: ["On(object_1, position_13)"]
  - id: ctx_cargo_07_correction_renumbered
    steps: |
      1. Pick up the green block.
      2. Place it on position 2 of layer 1.
      Actually, let me redo the list:
      1. Pick up the green block.
      2. Place it on position 5 of layer 1.
    goals: ["On(object_1, position_15)"]
  - id: ctx_cargo_08_think_block
    steps: |
      <think>
      The user wants the green block moved. I should pick up the green block and then place it
      on layer 2, maybe position 1 of layer 2. Or should I put the red ball somewhere?
      </think>
      1. Pick up the green block.
      2. Place it on position 1 of layer 2.
    goals: ["On(object_1, position_21)"]
  - id: ctx_cargo_09_json_array
    steps: |
      ["Pick up the green block.", "Place it on position 4 of layer 2."]
    goals: ["On(object_1, position_24)"]
  - id: ctx_cargo_10_two_actions_one_line
    steps: |
      1. Pick up the green block and place it on position 2 of layer 2.
    goals: ["On(object_1, position_22)"]
  - id: ctx_cargo_11_synonyms
    steps: |
      1. Fetch the green block.
      2. Deposit it on position 3 of layer 3.
    goals: ["On(object_1, position_33)"]
  - id: ctx_cargo_12_politeness
    steps: |
      1. Pick up the green block please.
      2. Set it down on position 5 of layer 3 for me.
    goals: ["On(object_1, position_35)"]
  - id: ctx_cargo_13_correction_names_step
    steps: |
      1. Pick up the green block.
      2. Place it on position 1 of layer 1.
      Correction: step 2 should be "Place it on position 3 of layer 3."
    goals: ["On(object_1, position_33)"]
  - id: ctx_cargo_14_top_layer
    steps: |
      1. Pick up the green block.
      2. Put it on the top layer.
    goals: ["On(object_1, layer_3)"]
  - id: ctx_cargo_15_ball_from_a_place
    steps: |
      1. Pick up the ball from position 3.
      2. Place it on position 1 of layer 3.
    goals: ["On(object_3, position_31)"]
  - id: ctx_cargo_16_ball_at_a_place
    steps: |
      1. Take the ball at position 2 of layer 3.
      2. Put it on position 3 of layer 3.
    goals: ["On(object_9, position_33)"]
  - id: ctx_cargo_17_shorter_name_after_a_pick
    steps: |
      1. Pick up the yellow block.
      2. Place the block on position 2 of layer 3.
    goals: ["On(object_4, position_32)"]
  - id: ctx_cargo_18_ambiguous_error
    steps: |
      1. Pick up the ball.
      2. Place it on position 1 of layer 3.
    goals: []
    errors: true
  - id: ctx_cargo_19_unknown_action
    steps: |
      1. Wipe the green block.
      2. Pick up the red ball.
    goals: ["Holding(object_9)"]
    errors: true
  - id: ctx_cargo_20_both
    steps: |
      1. Pick up the red ball and place it on position 1 of layer 3.
      2. Pick up the blue ball and place it on position 3 of layer 3.
    goals: ["On(object_9, position_31)", "On(object_3, position_33)"]
  - id: ctx_cargo_21_markdown_bold_table
    steps: |
      ## Plan
      | Step | Action |
      | --- | --- |
      | 1 | **Pick up** the green block |
      | 2 | **Place** it on position 5 of layer 3 |
    goals: ["On(object_1, position_35)"]
  - id: ctx_cargo_22_note_in_brackets
    steps: |
      1. Pick up the green block (it is light).
      2. Place it on position 4 of layer 1 (the free one).
    goals: ["On(object_1, position_14)"]
  - id: ctx_cargo_23_bold_unknown_verb
    steps: |
      ## Plan
      1. **Push** the red ball to the back of layer 3.
      2. **Pick up** the green block.
    goals: ["Holding(object_1)"]
    errors: true
  - id: ctx_cargo_24_bold_label_is_no_verb
    steps: |
      1. Pick up the green block.
      2. **Note:** the red ball stays on layer 3.
    goals: ["Holding(object_1)"]
