# Benchmark requests for the household service scene (paper Table III): 5 cases x 20 user requests, each with its acceptable goal sets.
#
# Scene state these goals were written against (data/scenes/household_service.xml):
#   table (living room)  table_position_1..7: chocolate, bread, cookie, nut, candy, potato_chips,
#                        cookie_box ("box of cookies"); table_position_8..18 free
#   bar (kitchen)        bar_position_1..5: coke, water, tea, milk, box; bar_front_1..5 free
#   fridge (kitchen)     closed; fridge_position_1 juice, fridge_position_2 free
#   counter_top, desk_top empty; the user sits at the desk ("me", "bring me" = desk_top)
#   shelf                layer_1: object_1 red block, object_2 green block; layer_2: object_3 blue
#                        block, object_4 yellow block; layer_3: object_5 red block, object_6 blue block
# "the red block" / "the blue block" are ambiguous here and are only used with their layer.
# `goals`: each string is one acceptable goal set (atoms joined by "; "); any one of them is right.
# "on my desk" / "on the desk" also accepts `desk`, "on the counter" also accepts `counter`.
# Opening the fridge is a means, not a goal: Open(fridge) is expected only when the user asks
# for it to be left open (or, as an accepted alternative, when the request orders it opened).
scene: household_service
cases:
  - id: bring_one
    title: Bring one item
    disturbances: [drop, block, move]
    requests:
      - text: "Bring me the milk."
        goals: ["On(milk, desk_top)"]
      - text: "Could you please bring me a coke?"
        goals: ["On(coke, desk_top)"]
      - text: "my desk is empty, could I have a coke?"
        goals: ["On(coke, desk_top)", "On(coke, desk)"]
      - text: "I'm hungry, can you get me the bread?"
        goals: ["On(bread, desk_top)"]
      - text: "plase bring me the chocolat"
        goals: ["On(chocolate, desk_top)"]
      - text: "Can I have some water, please?"
        goals: ["On(water, desk_top)"]
      - text: "Get me the potato chips, thanks!"
        goals: ["On(potato_chips, desk_top)"]
      - text: "I'd love a cup of tea... could you bring the tea over to me?"
        goals: ["On(tea, desk_top)"]
      - text: "Fetch me the nuts from the table please."
        goals: ["On(nut, desk_top)"]
      - text: "Would you mind bringing the box of cookies to my desk?"
        goals: ["On(cookie_box, desk_top)", "On(cookie_box, desk)"]
      - text: "i want the candy"
        goals: ["On(candy, desk_top)"]
      - text: "Bring the red drink to me."
        goals: ["On(coke, desk_top)"]
      - text: "Could you fetch the green block from the shelf for me?"
        goals: ["On(object_2, desk_top)"]
      - text: "I need the white carton from the bar."
        goals: ["On(milk, desk_top)"]
      - text: "Put the cookie on my desk, please."
        goals: ["On(cookie, desk_top)", "On(cookie, desk)"]
      - text: "Thirsty! Bring me the bottle of water."
        goals: ["On(water, desk_top)"]
      - text: "get me the yelow block plz"
        goals: ["On(object_4, desk_top)"]
      - text: "Can you bring me the thing on position 5 of the table?"
        goals: ["On(candy, desk_top)"]
      - text: "Could I have the green drink, please? Thank you!"
        goals: ["On(tea, desk_top)"]
      - text: "Hey robot, could you bring me the red block that's on layer 1?"
        goals: ["On(object_1, desk_top)"]

  - id: bring_several
    title: Bring several items
    disturbances: [drop, block, move]
    requests:
      - text: "Bring me the milk and the bread."
        goals: ["On(milk, desk_top); On(bread, desk_top)"]
      - text: "Could you please bring me a coke and the potato chips?"
        goals: ["On(coke, desk_top); On(potato_chips, desk_top)"]
      - text: "I'm having friends over, get me the candy, the cookie and the nut."
        goals: ["On(candy, desk_top); On(cookie, desk_top); On(nut, desk_top)"]
      - text: "plase bring me watter and chocolate"
        goals: ["On(water, desk_top); On(chocolate, desk_top)"]
      - text: "Can I have the tea and the box of cookies?"
        goals: ["On(tea, desk_top); On(cookie_box, desk_top)"]
      - text: "My desk is empty, I'd like the chocolate and the coke there."
        goals: ["On(chocolate, desk_top); On(coke, desk_top)", "On(chocolate, desk); On(coke, desk)"]
      - text: "Fetch me the water, the tea and the milk, please."
        goals: ["On(water, desk_top); On(tea, desk_top); On(milk, desk_top)"]
      - text: "I need the green block and the yellow block on my desk."
        goals: ["On(object_2, desk_top); On(object_4, desk_top)", "On(object_2, desk); On(object_4, desk)"]
      - text: "could u get me the coke n the chips"
        goals: ["On(coke, desk_top); On(potato_chips, desk_top)"]
      - text: "Snack time! Bring me the cookie and the candy, thanks!"
        goals: ["On(cookie, desk_top); On(candy, desk_top)"]
      - text: "Would you bring the nut and the potato chips over to me?"
        goals: ["On(nut, desk_top); On(potato_chips, desk_top)"]
      - text: "Bring me the red drink and the white one."
        goals: ["On(coke, desk_top); On(milk, desk_top)"]
      - text: "Please bring the bread, the milk and the chocolate to my desk."
        goals: ["On(bread, desk_top); On(milk, desk_top); On(chocolate, desk_top)",
                "On(bread, desk); On(milk, desk); On(chocolate, desk)"]
      - text: "I want the box of cookies and the milk."
        goals: ["On(cookie_box, desk_top); On(milk, desk_top)"]
      - text: "Hand me the things on position 1 and position 2 of the table."
        goals: ["On(chocolate, desk_top); On(bread, desk_top)"]
      - text: "Get me the tea and the cookie plz"
        goals: ["On(tea, desk_top); On(cookie, desk_top)"]
      - text: "I'm thirsty and hungry, could I have the water and the potato chips?"
        goals: ["On(water, desk_top); On(potato_chips, desk_top)"]
      - text: "Bring me the yellow block and the blue block from layer 2."
        goals: ["On(object_4, desk_top); On(object_3, desk_top)"]
      - text: "could you plase brng me the candy and the coke"
        goals: ["On(candy, desk_top); On(coke, desk_top)"]
      - text: "Can you bring me the chocolate, the nut and the cookie? Thank you so much!"
        goals: ["On(chocolate, desk_top); On(nut, desk_top); On(cookie, desk_top)"]

  - id: fridge
    title: Fetch from the closed fridge
    disturbances: [drop, close, block]
    requests:
      - text: "Bring me the juice from the fridge."
        goals: ["On(juice, desk_top)"]
      - text: "Could you please get me some juice? It's in the fridge."
        goals: ["On(juice, desk_top)"]
      - text: "I'm thirsty, I'd like a juice."
        goals: ["On(juice, desk_top)"]
      - text: "plase bring me the orange juice from the frige"
        goals: ["On(juice, desk_top)"]
      - text: "Can I have a glass of juice at my desk?"
        goals: ["On(juice, desk_top)", "On(juice, desk)"]
      - text: "Open the fridge and bring me the juice."
        goals: ["On(juice, desk_top)", "Open(fridge); On(juice, desk_top)"]
      - text: "Get me the juice, the fridge is closed so you'll have to open it."
        goals: ["On(juice, desk_top)"]
      - text: "Fetch me the juice please, and leave the fridge open afterwards."
        goals: ["On(juice, desk_top); Open(fridge)"]
      - text: "juice pls!"
        goals: ["On(juice, desk_top)"]
      - text: "Could you bring the orange drink that's in the fridge over to me? Thanks!"
        goals: ["On(juice, desk_top)"]
      - text: "I'd really like something cold. Could you grab the juice from the fridge for me?"
        goals: ["On(juice, desk_top)"]
      - text: "Bring me the juice and don't close the fridge, I'll take something else out later."
        goals: ["On(juice, desk_top); Open(fridge)"]
      - text: "hey robot get me the jiuce"
        goals: ["On(juice, desk_top)"]
      - text: "Can you put the juice on my desk?"
        goals: ["On(juice, desk_top)", "On(juice, desk)"]
      - text: "I'm working at my desk, can you fetch me the juice from the kitchen fridge?"
        goals: ["On(juice, desk_top)", "On(juice, desk)"]
      - text: "Would you be so kind as to bring me the juice?"
        goals: ["On(juice, desk_top)"]
      - text: "Go to the fridge, take out the juice and bring it to me."
        goals: ["On(juice, desk_top)"]
      - text: "There's juice in the fridge, right? I'd like it, please."
        goals: ["On(juice, desk_top)"]
      - text: "bring me teh juice form the fridge, thx"
        goals: ["On(juice, desk_top)"]
      - text: "Could I have the juice, please? You may need to open the fridge first."
        goals: ["On(juice, desk_top)"]

  - id: put_away
    title: Put items away
    disturbances: [drop, block, close, move]
    requests:
      - text: "Put the milk in the fridge, please."
        goals: ["On(milk, fridge)"]
      - text: "Could you put the bread on the counter?"
        goals: ["On(bread, counter_top)", "On(bread, counter)"]
      - text: "Put the coke on the table."
        goals: ["On(coke, table)"]
      - text: "Please put the green block on layer 3 of the shelf."
        goals: ["On(object_2, layer_3)"]
      - text: "plase put the chocolat on the counter top"
        goals: ["On(chocolate, counter_top)"]
      - text: "The potato chips go on the bar."
        goals: ["On(potato_chips, bar)"]
      - text: "Could you tidy the yellow block away onto layer 1?"
        goals: ["On(object_4, layer_1)"]
      - text: "Put the water on the table, thanks!"
        goals: ["On(water, table)"]
      - text: "Take the box of cookies to the kitchen counter."
        goals: ["On(cookie_box, counter_top)", "On(cookie_box, counter)"]
      - text: "Put the juice on the bar please."
        goals: ["On(juice, bar)"]
      - text: "Put the tea and the milk on the table."
        goals: ["On(tea, table); On(milk, table)"]
      - text: "the candy belongs on the shelf, layer 2"
        goals: ["On(candy, layer_2)"]
      - text: "Can you put the cookie on position 10 of the table?"
        goals: ["On(cookie, table_position_10)"]
      - text: "Could you put the red block from layer 3 on layer 1?"
        goals: ["On(object_5, layer_1)"]
      - text: "Put the nut and the chocolate on the counter, please."
        goals: ["On(nut, counter_top); On(chocolate, counter_top)", "On(nut, counter); On(chocolate, counter)"]
      - text: "i want the coke in the fridge to keep it cold"
        goals: ["On(coke, fridge)"]
      - text: "Move the blue block on layer 3 to layer 2."
        goals: ["On(object_6, layer_2)"]
      - text: "Please put the potato chips on layer 1 of the shelf and the candy on the counter top."
        goals: ["On(potato_chips, layer_1); On(candy, counter_top)"]
      - text: "put watr on counter plz"
        goals: ["On(water, counter_top)", "On(water, counter)"]
      - text: "Put the tea on the desk."
        goals: ["On(tea, desk_top)", "On(tea, desk)"]

  - id: go_somewhere
    title: Go somewhere
    disturbances: [close, move, block]
    requests:
      - text: "Go to the kitchen."
        goals: ["Near(kitchen)"]
      - text: "Could you please go to the fridge?"
        goals: ["Near(fridge)"]
      - text: "Come to my desk."
        goals: ["Near(desk)", "Near(desk_top)"]
      - text: "Head over to the bar, please."
        goals: ["Near(bar)"]
      - text: "Can you go to the counter?"
        goals: ["Near(counter)", "Near(counter_top)"]
      - text: "Go to the shelf."
        goals: ["Near(shelf)"]
      - text: "Drive to the table and wait there."
        goals: ["Near(table)"]
      - text: "Go to the kitchen and open the fridge."
        goals: ["Open(fridge)"]
      - text: "Please open the fridge."
        goals: ["Open(fridge)"]
      - text: "Go next to the milk."
        goals: ["Near(milk)"]
      - text: "Come over to me, please."
        goals: ["Near(desk_top)", "Near(desk)"]
      - text: "go to kitchn plz"
        goals: ["Near(kitchen)"]
      - text: "I'd like you to wait by the bar."
        goals: ["Near(bar)"]
      - text: "Go to the table and bring me the candy."
        goals: ["On(candy, desk_top)"]
      - text: "Go open the fridge door for me, please."
        goals: ["Open(fridge)"]
      - text: "Please go to the kitchen and put the coke on the counter."
        goals: ["On(coke, counter_top)", "On(coke, counter)"]
      - text: "Head to the table, thanks!"
        goals: ["Near(table)"]
      - text: "Go stand next to the bar and then come back to my desk."
        goals: ["Near(desk)", "Near(desk_top)"]
      - text: "Could you go over to the coke?"
        goals: ["Near(coke)"]
      - text: "plese go to the shelf and wait ther"
        goals: ["Near(shelf)"]
