# Held-out route instructions as people write them in buildings and outdoors, in styles the other
# sets say little of: long run-on sentences, typos, "u"/"ur", digits, "hang a left", "bear right",
# "veer", "head towards", "keep going", "once you hit", "on your 2 o'clock", "the third door
# down", "make your way to", "it's the one with the red door", "if you reach X you've gone too
# far", "go back the way you came", "face down X", "go away from X", "turn so X is behind you".
# FROZEN when first committed, before the parser was changed for issue 14: never tuned on, its
# misses never read while the parser changes; `langmap bench language` reports it as
# "held-out-routes". Do not edit an entry to make the parser pass.
#
# Format and conventions: heldout_people.yaml and sail.yaml, plus these readings:
# - "on your 2 o'clock" (1 to 5 o'clock) is side right, 7 to 11 o'clock side left.
# - "the third door down" is the third door (ordinal 3), not a counted distance.
# - "it's the one with the red door" said of where a clause goes confirms it: verify=at, red door.
# - "if you reach X you've gone too far" keeps the path short of X: constraint=not past, X on
#   the clause it bounds (the one before it).
# - "go back the way you came" is the turn around (heading back), as "the other way" is.
# - "face down X" is `face / towards / X`, as "turn so you are looking down X" is.
# - "go away from X" (and "walk away from X") moves off with X avoided: `go`, constraint=not near, X,
#   as "keep away from X" is.
# - "turn so X is behind you" is `face / away from / X`.
# - "you should be facing X" with nothing before it is `face / towards / X`.
annotates: all
directions:
  - text: "Go out the door and hang a left, then keep going till u hit the water fountain."
    sdcs: ["go | out of | door", "turn left | heading=left", "go | to | water fountain"]
  - text: "bear right at the fork and head towards the big windows"
    sdcs: ["go | to | fork", "turn right | heading=right", "go | towards | big window"]
  - text: "Once you hit the lobby, veer left and go past the elevators."
    sdcs: ["go | to | lobby", "turn left | heading=left", "go | past | elevator"]
  - text: "Walk 30 ft down the hallway, the lab is the 3rd door down on your right."
    sdcs: ["go | down | hallway | distance=9.14 m", "go | to | door | ordinal=3 | side=right"]
  - text: "Make your way to the cafeteria. It's the one with the red door."
    sdcs: ["go | to | cafeteria | verify=at, red door"]
  - text: "Go past the library, and if you reach the parking garage you've gone too far."
    sdcs: ["go | past | library | constraint=not past, parking garage"]
  - text: "Come out of the elevator and the printer will be on your 2 o'clock."
    sdcs: ["go | out of | elevator", "go | to | printer | side=right"]
  - text: "Go back the way you came and turn right at the second hallway."
    sdcs: ["turn around | heading=back", "go | to | hallway | ordinal=2", "turn right | heading=right"]
  - text: "keep going past 2 intersections then take the 3rd left"
    sdcs: ["go | past | intersection | ordinal=2", "turn left | ordinal=3 | heading=left"]
  - text: "walk down teh hall untill you see a big plant, the bathroom should be on your left"
    sdcs: ["go | down | hall", "go | to | big plant | verify=at, bathroom, left"]
  - text: "Head towards the parking lot, keep the fence on your left, and stop at the blue car."
    sdcs: ["go | towards | parking lot", "go | to | blue car | constraint=right of, fence, right"]
  - text: "Face down the hallway with the blue carpet."
    sdcs: ["face | towards | hallway | with | blue carpet"]
  - text: "Turn so the elevators are behind you and walk straight until you reach the glass doors."
    sdcs: ["face | away from | elevator", "go straight | to | glass door"]
  - text: "Go away from the easel and take the first right."
    sdcs: ["go | constraint=not near, easel", "turn right | ordinal=1 | heading=right"]
  - text: "You should be facing the sofa."
    sdcs: ["face | towards | sofa"]
  - text: "ok so u go straight down this corridor for like 50 meters and then u will see a big staircase on ur right, go up the stairs and the office is the second door on the left"
    sdcs: ["go straight | down | corridor | distance=50 m", "go | to | big staircase | side=right", "go | down | stair",
           "go | to | door | ordinal=2 | side=left"]
  - text: "Walk 2 blocks and make a right at the gas station."
    sdcs: ["go | distance=2 block", "go | to | gas station", "turn right | heading=right"]
  - text: "Veer left onto the gravel path and follow it to the bench."
    sdcs: ["turn left | to | gravel path", "go | down | gravel path", "go | to | bench"]
  - text: "Continue straight through 3 intersections, the bakery will be at your 10 o'clock."
    sdcs: ["go straight | through | intersection | ordinal=3", "go | to | bakery | side=left"]
  - text: "Go to the third office down. It's the one with the green door."
    sdcs: ["go | to | office | ordinal=3 | verify=at, green door"]
  - text: "head twoards the exit sign and go thru the double doors"
    sdcs: ["go | towards | exit sign", "go | through | double door"]
  - text: "Take the stairs up to the lounge, hang a right and walk to the end of the hall."
    sdcs: ["go | down | stair", "go | to | lounge", "turn right | heading=right", "go | at the end of | hall"]
  - text: "Turn around, go back the way you came, and stop at the vending machine."
    sdcs: ["turn around | heading=back", "go | to | vending machine"]
  - text: "Keep going until you hit a T, then bear left."
    sdcs: ["go | to | t intersection", "turn left | heading=left"]
  - text: "Once you hit the big tree, walk away from the river until you reach the fountain."
    sdcs: ["go | to | big tree", "go | to | fountain | constraint=not near, river"]
  - text: "Walk down the hall and the mailroom is the 4th door on ur left, if you reach the stairs you've gone too far."
    sdcs: ["go | down | hall", "go | to | door | ordinal=4 | side=left | constraint=not past, stair"]
  - text: "make your way to the main entrance and turn so the doors are behind you"
    sdcs: ["go | to | main entrance", "face | away from | door"]
  - text: "Go down the brick hallway, past the lamp, and face down the corridor with the fish pictures."
    sdcs: ["go | down | brick hallway", "go | past | lamp", "face | towards | corridor | with | fish picture"]
  - text: "Head towards the red building; the entrance is on your 3 o'clock."
    sdcs: ["go | towards | red building", "go | to | entrance | side=right"]
  - text: "Walk straight for 100 feet, you'll pass a parking lot on your right, then keep going until you hit the bus stop."
    sdcs: ["go straight | distance=30.48 m | verify=past, parking lot, right", "go | to | bus stop"]
