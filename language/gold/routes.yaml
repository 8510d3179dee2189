# Development set of route instructions as people write them in buildings and outdoors (issue 14):
# "face down X", "go away from X", "turn so X is behind you", "you should be facing X" with nothing
# before it, clock positions, "u"/"ur", "if you reach X you've gone too far", "the third door
# down", "it's the one with the X", "go back the way you came". Written after heldout_routes.yaml
# was frozen, without reading its misses; the parser IS tuned on this set.
# Format and conventions: heldout_routes.yaml (its header lists the readings of these phenomena).
annotates: all
directions:
  - text: "Face down the concrete hall."
    sdcs: ["face | towards | concrete hall"]
  - text: "turn right and face down the long corridor"
    sdcs: ["turn right | heading=right", "face | towards | long corridor"]
  - text: "Go away from the lamp."
    sdcs: ["go | constraint=not near, lamp"]
  - text: "walk away from the sofa to the end of the hall"
    sdcs: ["go | at the end of | hall | constraint=not near, sofa"]
  - text: "Turn so that the easel is behind you."
    sdcs: ["face | away from | easel"]
  - text: "turn so the window is behind you, then go forward two blocks"
    sdcs: ["face | away from | window", "go straight | distance=2 block"]
  - text: "You should be facing the coat rack."
    sdcs: ["face | towards | coat rack"]
  - text: "You should be facing the hall with the blue tiles. Go down it to the chair."
    sdcs: ["face | towards | hall | with | blue tile", "go | down | hall", "go | to | chair"]
  - text: "Go to the end of the hall. You should be facing the lamp."
    sdcs: ["go | at the end of | hall | verify=see, lamp"]
  - text: "The elevator is at your 2 o'clock."
    sdcs: ["go | to | elevator | side=right"]
  - text: "go to the desk on your 9 o'clock"
    sdcs: ["go | to | desk | side=left"]
  - text: "u go past the kitchen and turn left"
    sdcs: ["go | past | kitchen", "turn left | heading=left"]
  - text: "the copier is on ur right"
    sdcs: ["go | to | copier | side=right"]
  - text: "Walk down the corridor. If you reach the exit you've gone too far."
    sdcs: ["go | down | corridor | constraint=not past, exit"]
  - text: "go straight, if u get to the cafe u have gone too far"
    sdcs: ["go straight | constraint=not past, cafe"]
  - text: "The lab is the second door down on the left."
    sdcs: ["go | to | door | ordinal=2 | side=left"]
  - text: "Go to the fifth door down."
    sdcs: ["go | to | door | ordinal=5"]
  - text: "Go to the house at the corner, it's the one with the white fence."
    sdcs: ["go | to | house | near | corner | verify=at, white fence"]
  - text: "head back the way you came and turn left"
    sdcs: ["turn around | heading=back", "turn left | heading=left"]
  - text: "Turn around and go back the way you came to the elevator."
    sdcs: ["turn around | heading=back", "go | to | elevator"]
  - text: "Go back the way you came to the lobby."
    sdcs: ["turn around | heading=back", "go | to | lobby"]
  - text: "Make your way to the elevators and bear left."
    sdcs: ["go | to | elevator", "turn left | heading=left"]
  - text: "Once you hit the fountain, veer right towards the gate."
    sdcs: ["go | to | fountain", "turn right | towards | gate"]
  - text: "keep going till u reach the big oak tree"
    sdcs: ["go | to | big oak tree"]
  - text: "walk 40 m and head towards the parking lot"
    sdcs: ["go | distance=40 m", "go | towards | parking lot"]
  - text: "Go straight past the reception desk, it'll be on your right."
    sdcs: ["go straight | past | reception desk", "go | to | reception desk | side=right"]
  - text: "Go through the double doors and take an immediate left."
    sdcs: ["go | through | double door", "turn left | ordinal=1 | heading=left"]
  - text: "Go through the lobby, it's the last door on the left."
    sdcs: ["go | through | lobby", "go | to | door | ordinal=last | side=left"]
  - text: "You'll see the restrooms straight ahead."
    sdcs: ["go | to | restroom"]
  - text: "If you see the fountain, you went the wrong way."
    sdcs: ["go | constraint=not near, fountain"]
  - text: "Walk down the hall, if you reach the gym then you've gone too far."
    sdcs: ["go | down | hall | constraint=not past, gym"]
  - text: "You'll want to take the second right."
    sdcs: ["turn right | ordinal=2 | heading=right"]
  - text: "The room you're looking for is at the very end of the hall."
    sdcs: ["go | to | room | at the end of | hall"]
  - text: "turn rigth at the cafeteria and go strait"
    sdcs: ["go | to | cafeteria", "turn right | heading=right", "go straight"]
  - text: "after the bathrooms take your 1st right"
    sdcs: ["go | past | bathroom", "turn right | ordinal=1 | heading=right"]
  - text: "head down the hall, it's the door right after the water fountain"
    sdcs: ["go | down | hall", "go | to | door | after | water fountain"]
  - text: "walk til you get to the end of the hall"
    sdcs: ["go | at the end of | hall"]
  - text: "once ur at the top of the stairs turn right"
    sdcs: ["go | to | stair top", "turn right | heading=right"]
  - text: "go straight for about 5 min and you'll see the bank on your left"
    sdcs: ["go straight", "go | to | bank | side=left"]
  - text: "Head north on Main Street for two blocks, then make a right on Oak Ave."
    sdcs: ["go | down | main street | distance=2 block", "turn right | to | oak ave"]
  - text: "Go up to the second floor using the stairs."
    sdcs: ["go | to | floor | ordinal=2 | constraint=through, stair"]
  - text: "walk straight and then bear slightly left at the fork"
    sdcs: ["go straight", "go | to | fork", "turn left | heading=left"]
  - text: "go past the big tree and the bench, it's right next to the fountain"
    sdcs: ["go | past | big tree", "go | past | bench", "go | to | bench | next to | fountain"]
  - text: "When you come out of the elevator, go left and follow the signs to radiology."
    sdcs: ["go | out of | elevator", "turn left | heading=left", "go | down | sign", "go | to | radiology"]
  - text: "Keep walking till you see a red door on your left, thats it."
    sdcs: ["go | to | red door | side=left"]
  - text: "Make a sharp left after the cafe."
    sdcs: ["go | past | cafe", "turn left | heading=left"]
  - text: "Go diagonally across the lobby to the elevators."
    sdcs: ["go | through | lobby", "go | to | elevator"]
  - text: "walk to the end of the hall, hang a u-ey, and its the first door"
    sdcs: ["go | at the end of | hall", "turn around | heading=back", "go | to | door | ordinal=1"]
  - text: "Go straight, you can't miss it."
    sdcs: ["go straight"]
  - text: "Go right when you get off the elevator."
    sdcs: ["go | out of | elevator", "turn right | heading=right"]
  - text: "Go out the back door and the shed is straight ahead of you."
    sdcs: ["go | out of | back door", "go | to | shed"]
  - text: "The lounge is to the left of the elevators as you come out."
    sdcs: ["go | to | lounge | left of | elevator"]
  - text: "Once you pass the cafeteria, keep an eye out for the blue door."
    sdcs: ["go | past | cafeteria", "go | to | blue door"]
  - text: "go straight 2 blocks turn left"
    sdcs: ["go straight | distance=2 block", "turn left | heading=left"]
  - text: "Follow this road for about a mile."
    sdcs: ["go | down | road | distance=1609.34 m"]
  - text: "Walk a few steps forward and look to your right."
    sdcs: ["go straight | distance=2.25 m", "turn right | heading=right"]
  - text: "Go left, then straight."
    sdcs: ["turn left | heading=left", "go straight"]
  - text: "Proceed to the intersection and hang a louie."
    sdcs: ["go | to | intersection", "turn left | heading=left"]
  - text: "Cross the bridge and keep walking along the river."
    sdcs: ["go | through | bridge", "go | down | river"]
