# Development set of route directions as people write them (ordinals, sides, distances,
# negation, turning in place, floors and pictures, paragraphs, small errors, redundancy,
# thesis Ch. 8 Table 8.1, Fig. 8.3 and paraphrases). The parser IS tuned on these;
# heldout_people.yaml is the set it is not tuned on. Format and annotation conventions as
# in heldout_people.yaml (docs/contracts.md, "What a clause carries").
annotates: all
ordinals:
  - text: "go to the second door on your left"
    sdcs: ["go | to | door | ordinal=2 | side=left"]
  - text: "take a right at the third intersection and stop at the chair"
    sdcs: ["go | to | intersection | ordinal=3", "turn right | heading=right", "go | to | chair"]
  - text: "Enter the 3rd room on the right."
    sdcs: ["go | to | room | ordinal=3 | side=right"]
  - text: "Go to the first door."
    sdcs: ["go | to | door | ordinal=1"]
  - text: "turn left at the next corner"
    sdcs: ["go | to | corner | ordinal=1", "turn left | heading=left"]
  - text: "Go past the fourth door and stop."
    sdcs: ["go | past | door | ordinal=4"]
  - text: "Take the second left."
    sdcs: ["turn left | ordinal=2 | heading=left"]
  - text: "take your next right"
    sdcs: ["turn right | ordinal=1 | heading=right"]
  - text: "Stop at the last chair in the hall."
    sdcs: ["go | to | chair | in | hall | ordinal=-1"]
  - text: "go past three doors, then turn right"
    sdcs: ["go | past | door | ordinal=3", "turn right | heading=right"]
  - text: "The kitchen is the fifth door on the left."
    sdcs: ["go | to | door | ordinal=5 | side=left"]
  - text: "walk past the first two offices and enter the third"
    sdcs: ["go | past | office | ordinal=2", "go | to | office | ordinal=3"]
  - text: "turn right at the second hallway"
    sdcs: ["go | to | hallway | ordinal=2", "turn right | heading=right"]
  - text: "Go down the hall to the final door."
    sdcs: ["go | down | hall", "go | to | door | ordinal=-1"]
sides:
  - text: "the bathroom is on your left"
    sdcs: ["go | to | bathroom | side=left"]
  - text: "Go to the door on the right side."
    sdcs: ["go | to | door | side=right"]
  - text: "go through the door to your right"
    sdcs: ["go | through | door | side=right"]
  - text: "Enter the office on your left hand side."
    sdcs: ["go | to | office | side=left"]
  - text: "You will pass the elevators on your right."
    sdcs: ["go | past | elevator | side=right"]
  - text: "Walk towards the left door."
    sdcs: ["go | towards | door | side=left"]
  - text: "take the right hallway"
    sdcs: ["go | down | hallway | side=right"]
  - text: "stop at the plant on your left"
    sdcs: ["go | to | plant | side=left"]
  - text: "Go past the copier on your right and turn left."
    sdcs: ["go | past | copier | side=right", "turn left | heading=left"]
distances:
  - text: "walk 5 meters forward then turn left at the end of the hall"
    sdcs: ["go straight | distance=5 m", "go | at the end of | hall", "turn left | heading=left"]
  - text: "go forward one segment to the grassy hall"
    sdcs: ["go straight | to | grassy hall | distance=1 segment"]
  - text: "turn left, then go straight two blocks"
    sdcs: ["turn left | heading=left", "go straight | distance=2 block"]
  - text: "Go ten feet and stop."
    sdcs: ["go | distance=3.05 m"]
  - text: "drive 2.5 meters forward"
    sdcs: ["go straight | distance=2.5 m"]
  - text: "go down the hall about 30 feet"
    sdcs: ["go | down | hall | distance=9.14 m"]
  - text: "Move three intersections forward."
    sdcs: ["go straight | distance=3 intersection"]
  - text: "go two halls down and turn right"
    sdcs: ["go | distance=2 hall", "turn right | heading=right"]
  - text: "Walk forward 4 m."
    sdcs: ["go straight | distance=4 m"]
  - text: "go one block and take a left"
    sdcs: ["go | distance=1 block", "turn left | heading=left"]
  - text: "Go 20 yards past the fountain."
    sdcs: ["go | past | fountain | distance=18.29 m"]
  - text: "continue for another 2 segments"
    sdcs: ["go | distance=2 segment"]
  - text: "go forward a block"
    sdcs: ["go straight | distance=1 block"]
  - text: "travel seven metres along the corridor"
    sdcs: ["go | down | corridor | distance=7 m"]
  - text: "Go forward 10ft then turn right"
    sdcs: ["go straight | distance=3.05 m", "turn right | heading=right"]
negation:
  - text: "don't go into the kitchen, go to the lab"
    sdcs: ["go | to | lab | constraint=not into, kitchen"]
  - text: "Go to the lobby without going past the reception desk."
    sdcs: ["go | to | lobby | constraint=not past, reception desk"]
  - text: "avoid the stairs"
    sdcs: ["go | constraint=not near, stair"]
  - text: "Do not go through the kitchen."
    sdcs: ["go | constraint=not through, kitchen"]
  - text: "go to the printer but never pass the elevator"
    sdcs: ["go | to | printer | constraint=not past, elevator"]
  - text: "Walk to the exit, avoiding the construction area."
    sdcs: ["go | to | exit | constraint=not near, construction area"]
  - text: "Stay out of the conference room and go to the copier."
    sdcs: ["go | to | copier | constraint=not into, conference room"]
  - text: "Never enter the server room."
    sdcs: ["go | constraint=not into, server room"]
  - text: "Keep away from the windows while going to the desk."
    sdcs: ["go | to | desk | constraint=not near, window"]
turns:
  - text: "Turn right."
    sdcs: ["turn right | heading=right"]
  - text: "Turn around and walk to the sofa."
    sdcs: ["turn around | heading=back", "go | to | sofa"]
  - text: "face the easel"
    sdcs: ["face | towards | easel"]
  - text: "Make a U-turn."
    sdcs: ["turn around | heading=back"]
  - text: "go left"
    sdcs: ["turn left | heading=left"]
  - text: "Turn 90 degrees to the left."
    sdcs: ["turn left | heading=left"]
  - text: "turn left twice"
    sdcs: ["turn left | heading=left", "turn left | heading=left"]
  - text: "Face the window and then go forward."
    sdcs: ["face | towards | window", "go straight"]
  - text: "turn right and go down the hall"
    sdcs: ["turn right | heading=right", "go | down | hall"]
  - text: "Take a left at the lamp, then turn right."
    sdcs: ["go | to | lamp", "turn left | heading=left", "turn right | heading=right"]
  - text: "Turn left towards the windows."
    sdcs: ["turn left | towards | window"]
  - text: "hang a right"
    sdcs: ["turn right | heading=right"]
floors_and_pictures:
  - text: "go down the blue-tiled hall to the easel"
    sdcs: ["go | down | blue tiled hall", "go | to | easel"]
  - text: "Walk into the hallway with the brick floor."
    sdcs: ["go | to | hallway | with | brick floor"]
  - text: "Go to the hall with the fish picture."
    sdcs: ["go | to | hall | with | fish picture"]
  - text: "Follow the grassy hall until you see the lamp."
    sdcs: ["go | down | grassy hall", "go | to | lamp"]
  - text: "turn left onto the pink flowered carpet"
    sdcs: ["turn left | to | pink flowered carpet"]
  - text: "Stop at the picture of the eiffel tower."
    sdcs: ["go | to | eiffel tower picture"]
  - text: "go along the yellow corridor to the end"
    sdcs: ["go | down | yellow corridor"]
  - text: "Walk to the end of the wooden hallway."
    sdcs: ["go | at the end of | wooden hallway"]
  - text: "Go to the intersection with the octagon carpet and turn right."
    sdcs: ["go | to | intersection | with | octagon carpet", "turn right | heading=right"]
  - text: "Go to the butterfly picture at the end of the corridor."
    sdcs: ["go | to | butterfly picture | at the end of | corridor"]
  - text: "The chair is in the gray stone hallway."
    sdcs: ["go | to | chair | in | gray stone hallway"]
paragraphs:
  - text: "Go out the door and turn right. Walk down the hall past the bathrooms. The lab is the second door on the left after the water fountain."
    sdcs: ["go | out of | door", "turn right | heading=right", "go | down | hall", "go | past | bathroom",
           "go | to | door | after | water fountain | ordinal=2 | side=left"]
  - text: "From the elevators, go straight down the hall. Take the first right. Go past two doors; the copy room is on your left."
    sdcs: ["go straight | down | hall", "turn right | ordinal=1 | heading=right", "go | past | door | ordinal=2",
           "go | to | copy room | side=left"]
  - text: "Turn around. Walk forward until you get to the end of the corridor, then turn left. Go two blocks and stop at the lamp."
    sdcs: ["turn around | heading=back", "go straight | at the end of | corridor", "turn left | heading=left",
           "go | distance=2 block", "go | to | lamp"]
  - text: "Head out of the room and go left. Keep walking until the hallway ends. The printer is right there."
    sdcs: ["go | out of | room", "turn left | heading=left", "go | at the end of | hallway", "go | to | printer"]
  - text: "Okay, so you want to go straight ahead for about fifty feet, and then you'll see a big red door on your right. Go through it."
    sdcs: ["go straight | distance=15.24 m", "go | to | big red door | side=right", "go | through | big red door"]
small_errors:
  - text: "go to teh second door"
    sdcs: ["go | to | door | ordinal=2"]
  - text: "tunr left at the sofa"
    sdcs: ["go | to | sofa", "turn left | heading=left"]
  - text: "go straigt to the elevator"
    sdcs: ["go straight | to | elevator"]
  - text: "walk to the the door on your rigth"
    sdcs: ["go | to | door | side=right"]
  - text: "go past the the stairs and turn lfet"
    sdcs: ["go | past | stair", "turn left | heading=left"]
  - text: "Go to the kitchen go to the fridge"
    sdcs: ["go | to | kitchen", "go | to | fridge"]
redundancy:
  - text: "Go to the kitchen, the kitchen is the room at the end of the hall."
    sdcs: ["go | to | kitchen", "go | to | room | at the end of | hall"]
  - text: "Walk down the hall, all the way down, to the lounge."
    sdcs: ["go | down | hall", "go | to | lounge"]
  - text: "Go to the lamp. The lamp is next to the sofa."
    sdcs: ["go | to | lamp", "go | to | lamp | next to | sofa"]
chapter8:
  - text: "Navigate quickly to a car that is near the fire hydrant."
    sdcs: ["go | to | car | near | fire hydrant | mode=quickly"]
  - text: "Navigate quickly to the building that is near the traffic barrel."
    sdcs: ["go | to | building | near | traffic barrel | mode=quickly"]
  - text: "Stay to the left of the building; navigate quickly to a traffic barrel that is to the back of the building."
    sdcs: ["go | to | traffic barrel | behind | building | mode=quickly | constraint=left of, building, left"]
  - text: "Stay to the right of the car; navigate quickly to a traffic barrel that is behind the car."
    sdcs: ["go | to | traffic barrel | behind | car | mode=quickly | constraint=right of, car, right"]
  - text: "Stay to the left of the building; navigate quickly to a fire hydrant that is to the left of the building"
    sdcs: ["go | to | fire hydrant | left of | building | mode=quickly | constraint=left of, building, left"]
  - text: "Stay to the right of the car; navigate covertly to the right of the building that is behind the car."
    sdcs: ["go | right of | building | behind | car | mode=covertly | constraint=right of, car, right"]
  - text: "navigate covertly to a traffic barrel behind the building while staying left of the building"
    sdcs: ["go | to | traffic barrel | behind | building | mode=covertly | constraint=left of, building, left"]
  - text: "keep left of the car"
    sdcs: ["go | constraint=left of, car, left"]
  - text: "sneak over to the barrel"
    sdcs: ["go | to | barrel | mode=covertly"]
  - text: "hurry to the hydrant near the gas pump"
    sdcs: ["go | to | hydrant | near | gas pump | mode=quickly"]
  - text: "go around the building to the car"
    sdcs: ["go | to | car | constraint=around, building"]
  - text: "Quickly head to the traffic barrel, staying to the right of the car."
    sdcs: ["go | to | traffic barrel | mode=quickly | constraint=right of, car, right"]
  - text: "Move stealthily to the gas pump behind the building."
    sdcs: ["go | to | gas pump | behind | building | mode=covertly"]
  - text: "Carefully approach the car."
    sdcs: ["go | to | car | mode=carefully"]
  - text: "Go to the barrel along the wall of the building."
    sdcs: ["go | to | barrel | constraint=along, building wall"]
  - text: "Navigate to the hydrant as fast as you can."
    sdcs: ["go | to | hydrant | mode=quickly"]
  - text: "Stay to the left of the cars while you drive to the building."
    sdcs: ["go | to | building | constraint=left of, car, left"]
  - text: "Covertly navigate to the car behind the building, stay left of the building."
    sdcs: ["go | to | car | behind | building | mode=covertly | constraint=left of, building, left"]
  - text: "Go around the car and navigate covertly to the fire hydrant."
    sdcs: ["go | to | fire hydrant | mode=covertly | constraint=around, car"]
  - text: "Drive to the traffic barrel without passing the gas pump."
    sdcs: ["go | to | traffic barrel | constraint=not past, gas pump"]
  - text: "Go quietly to the building."
    sdcs: ["go | to | building | mode=covertly"]
  - text: "Go to the car near the building, keeping the building on your right."
    sdcs: ["go | to | car | near | building | constraint=left of, building, left"]
