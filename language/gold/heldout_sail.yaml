# Held-out route instructions in the style of MacMahon's SAIL corpus, written and annotated at the
# same time as sail.yaml, before the parser was changed for them. FROZEN when first committed:
# never tuned on, never read for its failures while the parser changed; `langmap bench language`
# reports it as "held-out-sail". Do not edit an entry to make the parser pass.
# Format and conventions: sail.yaml (verify=RELATION, LANDMARK[, SIDE] for a remark that
# confirms the clause before it).
annotates: all
directions:
  - text: "Walk down the yellow hallway until you reach the coat rack. You will pass a plant on your left."
    sdcs: ["go | down | yellow hallway", "go | to | coat rack | verify=past, plant, left"]
  - text: "Go to the end of the corridor; the floor there is brick."
    sdcs: ["go | at the end of | corridor | verify=in, brick floor"]
  - text: "Take the first right. You should see a sailboat picture ahead."
    sdcs: ["turn right | ordinal=1 | heading=right | verify=see, sailboat picture"]
  - text: "Go forward two blocks. The bench should be on your right."
    sdcs: ["go straight | distance=2 block | verify=at, bench, right"]
  - text: "Turn left at the lamp. There is a stool on your right along the way."
    sdcs: ["go | to | lamp", "turn left | heading=left | verify=past, stool, right"]
  - text: "Go down the wood-floored hall. This is position 3."
    sdcs: ["go | down | wood floored hall | verify=at, position 3"]
  - text: "Walk straight until you get to the intersection with the grass carpet."
    sdcs: ["go straight | to | intersection | with | grass carpet"]
  - text: "keep going until you see the lighthouse painting"
    sdcs: ["go | to | lighthouse painting"]
  - text: "Go all the way to the end of the black stone hall and turn left."
    sdcs: ["go | at the end of | black stone hall", "turn left | heading=left"]
  - text: "When you reach the dead end, turn around."
    sdcs: ["go | to | dead end", "turn around | heading=back"]
  - text: "Go three alleys forward, then take the second right."
    sdcs: ["go straight | distance=3 segment", "turn right | ordinal=2 | heading=right"]
  - text: "Move forward twice and face the easel."
    sdcs: ["go straight | distance=2 segment", "face | towards | easel"]
  - text: "Turn so that the wall is on your left."
    sdcs: ["face | towards | wall | side=left"]
  - text: "Turn so the coat rack is in front of you."
    sdcs: ["face | towards | coat rack"]
  - text: "Turn so that you are looking down the blue-tiled corridor."
    sdcs: ["face | towards | blue tiled corridor"]
  - text: "Walk forward with the wall on your right until you reach the chair."
    sdcs: ["go straight | constraint=left of, wall, left", "go | to | chair"]
  - text: "Go down the corridor with the butterfly pictures."
    sdcs: ["go | down | corridor | with | butterfly picture"]
  - text: "Follow the pink flowered carpet to the sofa."
    sdcs: ["go | down | pink flowered carpet", "go | to | sofa"]
  - text: "Take the gray hall to the end."
    sdcs: ["go | at the end of | gray hall"]
  - text: "Go past the horse picture and turn right at the next intersection."
    sdcs: ["go | past | horse picture", "go | to | intersection | ordinal=1", "turn right | heading=right"]
  - text: "Go past the lamp, then right, then to the easel."
    sdcs: ["go | past | lamp", "turn right | heading=right", "go | to | easel"]
  - text: "Turn rihgt and go to teh sofa."
    sdcs: ["turn right | heading=right", "go | to | sofa"]
  - text: "Face the hall with the octagon carpet."
    sdcs: ["face | towards | hall | with | octagon carpet"]
  - text: "Walk along the brick hallway. It's the hallway with the fish picture."
    sdcs: ["go | down | brick hallway | verify=past, fish picture"]
  - text: "Head toward the stool. You'll pass a butterfly painting on your left."
    sdcs: ["go | towards | stool | verify=past, butterfly painting, left"]
  - text: "Turn right and walk two segments. You should be at position 7."
    sdcs: ["turn right | heading=right", "go | distance=2 segment | verify=at, position 7"]
  - text: "Go forward once. The floor there is wooden."
    sdcs: ["go straight | distance=1 segment | verify=in, wooden floor"]
  - text: "go to the end of the hall and turn so that the plant is on your right"
    sdcs: ["go | at the end of | hall", "face | towards | plant | side=right"]
  - text: "Turn around, so you face the other way, and go two blocks."
    sdcs: ["turn around | heading=back", "go | distance=2 block"]
  - text: "Take the concrete hall past the fish picture to the bench."
    sdcs: ["go | down | concrete hall", "go | past | fish picture", "go | to | bench"]
