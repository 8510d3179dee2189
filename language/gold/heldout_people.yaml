# Held-out route directions as people write them: counts and ordinals, sides, distances,
# negation, turning in place, floors and pictures as landmarks, paragraphs, small errors,
# redundancy, and thesis Ch. 8 constraint/mode commands. FROZEN when first committed: it was
# written before the parser learned these fields and is never tuned on; `langmap bench
# language` reports it as "held-out-people". Do not edit an entry to make the parser pass.
#
# Every field is annotated (`annotates: all`): a field not written is null (or no
# constraints). Each SDC is "verb | relation | landmark | nav_relation | nav_landmark"
# followed by any of these keyed parts, each in its own `|` part:
#   ordinal=N           which instance, counted in the order the robot meets them; last = -1
#   distance=V UNIT     UNIT m (feet and yards converted, 2 decimals) or a count: block,
#                       segment, intersection, hall, door, place
#   side=left|right     the side of the path the landmark is on
#   mode=quickly|covertly|carefully
#   heading=left|right|back|ahead
#   constraint=[not ]RELATION, LANDMARK[, SIDE]   (one part per constraint)
# Conventions of the ideal reading (docs/contracts.md, "What a clause carries"):
# - "turn left/right" with no landmark has heading left/right, "turn around" heading back; a
#   turn with a landmark ("turn left to the sofa") leaves heading null. "face X" keeps verb face.
# - "the next X" is ordinal 1 (the first met from here); "past N Xs" is the N-th X passed.
#   An ordinal on a turn ("take the second left") counts the openings on that side.
# - A count of places passed with no relation ("go two blocks", "three doors down") is a
#   distance and never a landmark.
# - A constraint-only sentence ("stay left of X", "don't go into X", "avoid X") belongs to the
#   clause it is said with ("while", "without", ", staying ..."), else to the next clause,
#   else (last, or after "but") to the one before. "keep X on your left" keeps the path to
#   the right of X. "avoid X" is "not near X"; "stay out of X" is "not into X".
# - "X is / will be on your left" goes to X; "X is the third door" goes to the door.
# - "at the end" with no "of ..." names nothing; "the picture of a fish" is "fish picture".
annotates: all
directions:
  - text: "Go to the second door on your left."
    sdcs: ["go | to | door | ordinal=2 | side=left"]
  - text: "take the third right and then stop at the water cooler"
    sdcs: ["turn right | ordinal=3 | heading=right", "go | to | water cooler"]
  - text: "Walk about 10 feet forward, then turn left."
    sdcs: ["go straight | distance=3.05 m", "turn left | heading=left"]
  - text: "Move forward two segments to the lamp."
    sdcs: ["go straight | to | lamp | distance=2 segment"]
  - text: "Don't go into the kitchen; head to the lab instead."
    sdcs: ["go | to | lab | constraint=not into, kitchen"]
  - text: "Avoid the stairwell and go to the elevator."
    sdcs: ["go | to | elevator | constraint=not near, stairwell"]
  - text: "Turn around."
    sdcs: ["turn around | heading=back"]
  - text: "Turn to face the coat rack."
    sdcs: ["face | towards | coat rack"]
  - text: "Go to the end of the hall and turn right."
    sdcs: ["go | at the end of | hall", "turn right | heading=right"]
  - text: "Walk down the blue-tiled hallway until you get to the chair."
    sdcs: ["go | down | blue tiled hallway", "go | to | chair"]
  - text: "go down the hall with the fish pictures"
    sdcs: ["go | down | hall | with | fish picture"]
  - text: "Take the hallway with the brick floor all the way to the end."
    sdcs: ["go | down | hallway | with | brick floor"]
  - text: "Stay to the left of the building and navigate quickly to the car."
    sdcs: ["go | to | car | mode=quickly | constraint=left of, building, left"]
  - text: "Sneak up to the traffic barrel behind the gas station."
    sdcs: ["go | to | traffic barrel | behind | gas station | mode=covertly"]
  - text: "Go around the parked truck and stop next to the hydrant."
    sdcs: ["go | next to | hydrant | constraint=around, parked truck"]
  - text: "Hurry over to the fire hydrant that is near the gas pump!"
    sdcs: ["go | to | fire hydrant | near | gas pump | mode=quickly"]
  - text: "Without going through the lobby, make your way to the cafeteria."
    sdcs: ["go | to | cafeteria | constraint=not through, lobby"]
  - text: "Walk along the wall until you reach the window."
    sdcs: ["go | to | window | constraint=along, wall"]
  - text: "Go straight for two blocks, then hang a left."
    sdcs: ["go straight | distance=2 block", "turn left | heading=left"]
  - text: "Go past the first intersection and turn right at the second one."
    sdcs: ["go | past | intersection | ordinal=1", "go | to | intersection | ordinal=2", "turn right | heading=right"]
  - text: "head up the corridor and turn left at the water fountain"
    sdcs: ["go | down | corridor", "go | to | water fountain", "turn left | heading=left"]
  - text: "At the T intersection, turn left."
    sdcs: ["go | to | t intersection", "turn left | heading=left"]
  - text: "Go to the last door on the right."
    sdcs: ["go | to | door | ordinal=-1 | side=right"]
  - text: "Once you pass the elevators, it's the next door on your left."
    sdcs: ["go | past | elevator", "go | to | door | ordinal=1 | side=left"]
  - text: "Turn right. Go forward 3 meters. Turn left. Stop at the plant."
    sdcs: ["turn right | heading=right", "go straight | distance=3 m", "turn left | heading=left", "go | to | plant"]
  - text: "Keep to the right of the cars and sneak to the building."
    sdcs: ["go | to | building | mode=covertly | constraint=right of, car, right"]
  - text: "Go quickly to the red car near the fire hydrant."
    sdcs: ["go | to | red car | near | fire hydrant | mode=quickly"]
  - text: "Carefully go down the stairs."
    sdcs: ["go | down | stair | mode=carefully"]
  - text: "Go through the double doors, then take your first left."
    sdcs: ["go | through | double door", "turn left | ordinal=1 | heading=left"]
  - text: "Walk down the corridor past two doors; the office is the third door on your right."
    sdcs: ["go | down | corridor", "go | past | door | ordinal=2", "go | to | door | ordinal=3 | side=right"]
  - text: "Go left at the fork."
    sdcs: ["go | to | fork", "turn left | heading=left"]
  - text: "When you see the sofa on your right, turn left."
    sdcs: ["go | to | sofa | side=right", "turn left | heading=left"]
  - text: "Go two doors down and enter the room on the left."
    sdcs: ["go | distance=2 door", "go | to | room | side=left"]
  - text: "Proceed about 20 m along the road, keeping left of the parked cars."
    sdcs: ["go | down | road | distance=20 m | constraint=left of, parked car, left"]
  - text: "Go straight ahead until the hallway ends, then turn right."
    sdcs: ["go straight | at the end of | hallway", "turn right | heading=right"]
  - text: "Turn left and walk 50 feet; the restroom is on your right."
    sdcs: ["turn left | heading=left", "go | distance=15.24 m", "go | to | restroom | side=right"]
  - text: "Trun right at the next intersection."
    sdcs: ["go | to | intersection | ordinal=1", "turn right | heading=right"]
  - text: "Exit the office and turn right. Go down the hallway with the green carpet. At the end, take a left. The lounge is the first room on your left."
    sdcs: ["go | out of | office", "turn right | heading=right", "go | down | hallway | with | green carpet", "turn left | heading=left", "go | to | room | ordinal=1 | side=left"]
  - text: "Navigate covertly to the building that is behind the car while keeping to the right of the car."
    sdcs: ["go | to | building | behind | car | mode=covertly | constraint=right of, car, right"]
  - text: "Go towards the exit but don't go past the vending machines."
    sdcs: ["go | towards | exit | constraint=not past, vending machine"]
  - text: "Stay away from the windows and go to the desk."
    sdcs: ["go | to | desk | constraint=not near, window"]
  - text: "walk forward two intersections and stop at the easel"
    sdcs: ["go straight | distance=2 intersection", "go | to | easel"]
  - text: "Turn around, and go back three meters."
    sdcs: ["turn around | heading=back", "go | distance=3 m"]
  - text: "Go to the third intersection and face the lamp."
    sdcs: ["go | to | intersection | ordinal=3", "face | towards | lamp"]
  - text: "In the hall with the butterfly pictures, turn left."
    sdcs: ["go | to | hall | with | butterfly picture", "turn left | heading=left"]
  - text: "Move forward until you reach the brick floor, then turn right and go one block."
    sdcs: ["go straight | to | brick floor", "turn right | heading=right", "go | distance=1 block"]
  - text: "Go to the car, but avoid the grass."
    sdcs: ["go | to | car | constraint=not near, grass"]
  - text: "go past the lamp and take the next right"
    sdcs: ["go | past | lamp", "turn right | ordinal=1 | heading=right"]
  - text: "Go straight through the intersection and keep going until you see a picture of a fish on the wall."
    sdcs: ["go straight | through | intersection", "go | to | fish picture | on | wall"]
  - text: "Get to the hydrant fast, keep the building on your left."
    sdcs: ["go | to | hydrant | mode=quickly | constraint=right of, building, right"]
  - text: "Turn left, so that you are facing the elevators."
    sdcs: ["turn left | heading=left", "face | towards | elevator"]
  - text: "Enter the 2nd door on the right-hand side."
    sdcs: ["go | to | door | ordinal=2 | side=right"]
  - text: "Go down the long corridor and enter the second room on your left."
    sdcs: ["go | down | long corridor", "go | to | room | ordinal=2 | side=left"]
  - text: "Head towards the fountain quickly but stay out of the garden."
    sdcs: ["go | towards | fountain | mode=quickly | constraint=not into, garden"]
  - text: "Go past the chairs and then turn right when the hall ends."
    sdcs: ["go | past | chair", "go | at the end of | hall", "turn right | heading=right"]
  - text: "OK so from here go straight ahead. You'll pass a couple of offices on your left. Keep going until you hit the big blue carpet, then turn right. The printer will be in front of you."
    sdcs: ["go straight", "go | past | office | ordinal=2 | side=left", "go | to | big blue carpet", "turn right | heading=right", "go | to | printer"]
  - text: "Rotate 180 degrees and go to the door."
    sdcs: ["turn around | heading=back", "go | to | door"]
  - text: "Head down the hall and turn left at the water fountain, the bathroom is the second door."
    sdcs: ["go | down | hall", "go | to | water fountain", "turn left | heading=left", "go | to | door | ordinal=2"]
  - text: "Don't take the elevator. Go through the doors on your right and up the stairs."
    sdcs: ["go | through | door | side=right | constraint=not through, elevator", "go | down | stair"]
  - text: "go to the the kitchen and stop by the fridge"
    sdcs: ["go | to | kitchen", "go | near | fridge"]
  - text: "Please walk to the yellow hallway, then go left and walk two blocks until you reach the chair."
    sdcs: ["go | to | yellow hallway", "turn left | heading=left", "go | to | chair | distance=2 block"]
  - text: "Go forward 5m and stop."
    sdcs: ["go straight | distance=5 m"]
