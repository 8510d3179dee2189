# Development set of route instructions in the style of MacMahon's SAIL corpus (people directing
# someone through hallways named by their floors and pictures): "until you reach", "at the end of
# the hall", "go two alleys", "take the second left", "with the wall on your left", "face X",
# "X should be on your left", "you are at position N", "the hall with the fish picture", colour
# and material names, "turn so that X is on your right", "go past X", dead ends, ellipsis, typos,
# and remarks that only confirm the way. Written and annotated before the parser was changed for
# them (FROZEN at that commit; later edits only add entries, never change one). The parser IS
# tuned on this set; heldout_sail.yaml, written at the same time, is not.
#
# Format and conventions as in heldout_people.yaml, plus one keyed part per verification:
#   verify=RELATION, LANDMARK[, SIDE]   a statement that confirms the clause before it, not a
#                                       move: `past` (the clause's path passes it), `at` (the
#                                       clause ends at it, beside it on SIDE), `in` (the clause
#                                       ends in that region or on that floor), `see` (in view
#                                       where the clause ends)
# Conventions of the ideal reading:
# - A remark ("you'll pass X on your right", "there is X on your left along the way", "you
#   should see X", "X should be on your left", "the floor there is concrete", "it's the hall
#   with the X", "you are at position 4") confirms the clause before it; "the hall with X" is
#   `in` X when X is a floor or carpet, `past` X when it is a thing on the way. A remark that follows
#   a clause that does not say where it ends ("go straight ahead. You'll pass two offices")
#   says how far it goes and stays a clause, as in people.yaml.
# - "turn so that X is in front of you", "turn so you are looking down X" are `face X`; "turn
#   so that X is on your right" is `face X` with side right (where X ends up); "turn around so
#   you face the other way" is only the turn around.
# - "go two alleys", "forward twice" are counted segments; "once" is one segment.
# - "with the wall on your left" keeps the path to the right of the wall.
annotates: all
remarks:
  - text: "Go down the hall to the easel. You'll pass a couch on your right."
    sdcs: ["go | down | hall", "go | to | easel | verify=past, couch, right"]
  - text: "Take the second left. There is a lamp on your left along the way."
    sdcs: ["turn left | ordinal=2 | heading=left | verify=past, lamp, left"]
  - text: "Walk to the end of the hallway. The floor there is concrete."
    sdcs: ["go | at the end of | hallway | verify=in, concrete floor"]
  - text: "Follow the wooden hall to the chair. You should see a fish picture."
    sdcs: ["go | down | wooden hall", "go | to | chair | verify=see, fish picture"]
  - text: "Turn right at the intersection, then go forward two segments. The easel should be on your left."
    sdcs: ["go | to | intersection", "turn right | heading=right", "go straight | distance=2 segment | verify=at, easel, left"]
  - text: "Go straight one block. It's the hall with the flowered carpet."
    sdcs: ["go straight | distance=1 block | verify=in, flowered carpet"]
  - text: "Go forward three alleys. You are at position 5."
    sdcs: ["go straight | distance=3 segment | verify=at, position 5"]
  - text: "turn left and walk down the brick hall. you will pass a bench on your right."
    sdcs: ["turn left | heading=left", "go | down | brick hall | verify=past, bench, right"]
  - text: "Go to the second intersection. That hallway has blue tiles."
    sdcs: ["go | to | intersection | ordinal=2 | verify=in, blue tile"]
  - text: "Head to the coat rack; the lamp should be on your right."
    sdcs: ["go | to | coat rack | verify=at, lamp, right"]
  - text: "Go past the stool. You should now be at position 2."
    sdcs: ["go | past | stool | verify=at, position 2"]
until:
  - text: "Go straight until you reach the easel."
    sdcs: ["go straight | to | easel"]
  - text: "Walk down the grassy hall until you get to the sofa."
    sdcs: ["go | down | grassy hall", "go | to | sofa"]
  - text: "go forward until you see the butterfly picture"
    sdcs: ["go straight | to | butterfly picture"]
  - text: "Continue until you reach the end of the hall, then turn left."
    sdcs: ["go | at the end of | hall", "turn left | heading=left"]
  - text: "Walk along the pink flowered carpet until you get to the chair."
    sdcs: ["go | down | pink flowered carpet", "go | to | chair"]
ends:
  - text: "At the end of the hall, turn right."
    sdcs: ["go | at the end of | hall", "turn right | heading=right"]
  - text: "Go to the dead end."
    sdcs: ["go | to | dead end"]
  - text: "Go down the concrete hallway to the dead end and turn around."
    sdcs: ["go | down | concrete hallway", "go | to | dead end", "turn around | heading=back"]
counts:
  - text: "Go two alleys and turn right."
    sdcs: ["go | distance=2 segment", "turn right | heading=right"]
  - text: "Take the second right."
    sdcs: ["turn right | ordinal=2 | heading=right"]
  - text: "Walk forward twice."
    sdcs: ["go straight | distance=2 segment"]
  - text: "Move forward once, then take the third left."
    sdcs: ["go straight | distance=1 segment", "turn left | ordinal=3 | heading=left"]
facing:
  - text: "Face the octagon carpet."
    sdcs: ["face | towards | octagon carpet"]
  - text: "Turn so that the lamp is on your right."
    sdcs: ["face | towards | lamp | side=right"]
  - text: "Turn so that the easel is in front of you."
    sdcs: ["face | towards | easel"]
  - text: "turn so you are looking down the gray hallway"
    sdcs: ["face | towards | gray hallway"]
  - text: "Turn around so you face the other way and go to the stool."
    sdcs: ["turn around | heading=back", "go | to | stool"]
  - text: "Look at the sofa."
    sdcs: ["face | towards | sofa"]
  - text: "Walk forward with the wall on your left."
    sdcs: ["go straight | constraint=right of, wall, right"]
halls:
  - text: "Go down the hall with the fish picture."
    sdcs: ["go | down | hall | with | fish picture"]
  - text: "Take the blue-tiled hall to the intersection with the octagon carpet."
    sdcs: ["go | down | blue tiled hall", "go | to | intersection | with | octagon carpet"]
  - text: "Go down the hallway with the tower pictures until you reach the wooden floor."
    sdcs: ["go | down | hallway | with | tower picture", "go | to | wooden floor"]
  - text: "Turn left into the grey corridor."
    sdcs: ["turn left | to | grey corridor"]
  - text: "Go past the butterfly picture and stop at the brick intersection."
    sdcs: ["go | past | butterfly picture", "go | to | brick intersection"]
ellipsis_and_typos:
  - text: "Turn left. Then right. Then go to the lamp."
    sdcs: ["turn left | heading=left", "turn right | heading=right", "go | to | lamp"]
  - text: "trun right at teh end of the hall"
    sdcs: ["go | at the end of | hall", "turn right | heading=right"]
  - text: "Go forward to the easel, then left, then two more blocks."
    sdcs: ["go straight | to | easel", "turn left | heading=left", "go | distance=2 block"]
  - text: "Go to the end of the hall where it meets another hall (don't turn into the brick hall)."
    sdcs: ["go | at the end of | hall | constraint=not into, brick hall"]
