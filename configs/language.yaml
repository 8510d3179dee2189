# Language tables (thesis §3.1 SDCs, §5.1 extended SDCs, §5.2 annotations and behaviors).
# Everything the parser knows about English phrasing is here, as data. Phrases are
# lower-case token sequences; matching is longest-first. Keys map to the normalized term.

# Words dropped wherever they stand in a clause.
filler_words: [please, kindly, just, simply, now, okay, ok, also, hey, um, uh, again, immediately, directly,
               instead, there, here, actually, basically, really, diagonally]

# Phrases dropped at the start of a clause (politeness, sequencing).
filler_prefixes:
  - could you
  - can you
  - would you
  - will you
  - would you mind
  - i want you to
  - i would like you to
  - i need you to
  - i would like to
  - you should
  - you need to
  - you have to
  - you must
  - you will
  - you want to
  - you can
  - we need to
  - let us
  - first
  - first of all
  - next
  - finally
  - lastly
  - afterwards
  - after that
  - from where you are
  - from where you stand
  - make sure to
  - make sure you
  - be sure to
  - try to
  - remember to
  - you are going to
  - you will want to
  - you would want to
  - you may want to
  - you might want to
  - you are going to want to
  - you are gonna
  - you want to
  - you
  - you are
  - you will be

# Phrases dropped at the end of a clause.
filler_suffixes: [thanks, thank you, for me, if you can, if you could, from here, from there, right away, right now]

# Phrases dropped wherever they stand ("go all the way down the hall" = go down the hall).
filler_phrases: [all the way]

# Compass directions right after the verb ("continue east to the coat rack"): the robot's map
# frame has no compass, so they are dropped with a warning; "the east stairwell" keeps its word.
compass_words: [north, south, east, west, northeast, northwest, southeast, southwest, northward, northwards,
                southward, southwards, eastward, eastwards, westward, westwards, northbound, southbound,
                eastbound, westbound]

# "around the corner": the path bends there; a corner is nothing to go around, so it is no
# path constraint (dropped with a warning). Around anything else is (thesis Ch. 8).
bend_relations: [around, round]
bend_words: [corner, bend, curve]

# Saying the path runs to the end without naming the end: read as "to the end".
to_the_end: [until you can not go any further, until you can not go further, until you can go no further,
             as far as you can go, as far as you can, as far as it goes, as far as possible]

# "until the floor turns to brick": the floor ahead is named by what it becomes ("the brick floor").
becomes: [turns to, turns into, changes to, changes into, becomes, switches to]

# What the end of a hall looks like, said after it ("to the end of the hall where it meets another
# hall"): the rest of the clause describes the end just named, and is read as said.
end_descriptions: [where it meets, where it joins, where it runs into, where it hits, where it ends in,
                   where it ends at]

# A turn said with what it is for ("turn so that the lamp is on your right", "turn so you are
# looking down the hall") is a `face`; "turn around so you face the other way" only turns around.
turn_so_verbs: [turn, rotate, turn yourself, turn around, spin around]
turn_so_markers: [so that, so]
facing_phrases: [you are facing, you face, you are looking down, you are looking at, you are looking towards,
                 you are looking, you look down, you look at, you can see, you see, facing, looking down,
                 looking at, you are looking straight down, you are pointed towards, you are pointing towards]
other_way: [the other way, the opposite way, the other direction, the opposite direction, the way you came,
            back the way you came]
in_front: [in front of you, right in front of you, directly in front of you, ahead of you, straight ahead,
           directly ahead, ahead, before you, straight ahead of you, directly ahead of you, just ahead, up ahead,
           right ahead]

# Remarks that confirm the clause before them rather than move (docs/contracts.md,
# `verifications`). An opening phrase gives the relation; the landmark and a side follow.
remark_openers:
  you will pass: past
  you pass: past
  you will go past: past
  you will walk past: past
  you will be passing: past
  you should pass: past
  you should go past: past
  you should see: see
  you should be able to see: see
  you will be able to see: see
  you can see: see
  you should be facing: see
  you should be looking at: see
  you should be at: at
  you should be next to: at
  you should be by: at
  you should be near: at
  you are at: at
  you will be at: at
  you should be in: in
  you should be on: in
  you are in: in
  you are on: in
  this is: at
  it is: at
  that is: at
  there should be: at
# "there is a lamp on your left along the way": a thing said to be there is passed only when
# the words say it is on the way; else it is a description, which is where to go.
remark_there: [there is, there are, there will be]
remark_on_the_way: [along the way, on the way, on the way there, on your way, as you go, as you walk]
# "the lamp should be on your right": a subject, then one of these, then where it is.
remark_copulas: [should be]
# "the floor there is concrete": the floor where the clause ends is the concrete floor.
remark_floor_subjects: [floor, flooring, carpet, carpeting, ground]
# "that hall has blue tiles", "it is the hall with the fish picture": what the hall has is its
# floor (`in`) when it is a region or a material, else a thing passed on the way (`past`).
remark_has: [has, have]
floor_materials: [concrete, cement, brick, wood, stone, marble, linoleum, tile, carpet, grass, flower, stones,
                  bricks, tiles, flowers]
# "face down the hall" looks along it: what is faced is the hall (`face / towards / hall`).
faced_relations: [down]
# "walk away from the sofa" moves with the sofa avoided (a `not near` constraint, as "keep away
# from" is); "face away from the sofa", and "turn so the sofa is behind you", face `away from` it.
away_from: [away from]
behind_you: [behind you, at your back, in back of you]
# "go back the way you came": a turn around, then the rest of the clause as a move. Said right
# after a turn around it is that same turn.
way_back: [go back the way you came, head back the way you came, walk back the way you came,
           go back the way you came from, head back the way you came from, walk back the way you came from,
           retrace your steps]
# "if you reach the stairs you've gone too far": the path stops short of the stairs (a `not past`
# constraint on the clause it bounds, the one before it).
too_far_openers: [if you reach, if you get to, if you hit, if you see, if you come to, if you pass, if you go past,
                  if you get past, if you end up at, if you end up in, once you reach, once you see, once you pass]
# The ending gives the relation: too far is past it; the wrong way is anywhere near it.
too_far_endings:
  you have gone too far: past
  then you have gone too far: past
  you went too far: past
  you are too far: past
  you have gone past it: past
  you have gone a bit too far: past
  you have come too far: past
  you have walked too far: past
  you have overshot: past
  you went the wrong way: near
  you have gone the wrong way: near
  then you have gone the wrong way: near
  you are going the wrong way: near

# "the third door down", "the second door down on the left": the count runs down the hall said
# before; the word adds nothing when it ends the landmark.
counted_down: [down]
# "the room you are looking for is at the end of the hall": the listener's wish names nothing.
sought_phrases: [you are looking for, you want, you need, you are searching for, you are after, you seek]
# "go straight for 5 minutes": a time says no distance (dropped with a warning).
time_units: [second, seconds, sec, secs, minute, minutes, min, mins, hour, hours]
# "make a right on Oak Ave": a turn on a street turns onto it (`to`), as "turn left onto" does;
# "walk on Main Street" is walking (down) it, "walk on to the park" walking on.
turned_onto: ["on", upon]
# A clause that only says the way is done ("..., that's it"): nothing to read.
closing_remarks: [that is it, this is it, there it is, that is the one, this is the one, you have arrived,
                  you are there, you made it, you will be there, you can not miss it, can not miss it,
                  you will not miss it, you should not miss it]
# "the lounge is left of the elevators as you come out": what the listener is doing then ends
# the landmark before it (and, not understood, is a warning).
listener_clauses: [as you, while you, when you, once you, after you, before you, if you]
# "go past the tree and the bench": a landmark alone after "and" is passed as the one before it was.
repeated_relations: [past, through, down]
# "it's the one with the red door": where the clause goes has it (`at`).
one_with: [the one with, one with, the one that has, the one having]
# "walk forward twice": a move said N times, with nothing to move to, goes N of these.
repeat_unit: segment
repeated_moves: [go, go straight]

# Landmarks said by a letter alone ("until you reach a T"): what the letter stands for.
letter_landmarks: {t: t intersection, y: y intersection}

# "the chair is number 4": after a copula, a count of the subject (the fourth chair).
count_nouns: [number, position]


# Clause separators besides , ; . ! ? (thesis §3.1: directions are sequential). "but" also
# says that a constraint after it belongs to the clause before (docs/contracts.md).
clause_separators: [and then, then, and, after that, afterwards, but, but then, so that, so]

# Words that open a clause of their own and stay in it: what follows them goes with the
# clause they are said with ("... while staying left of the building", "without going
# through the lobby"; thesis Ch. 8 action constraints).
clause_openers: [while, whilst, without, avoiding, staying, keeping, remaining]
# Of those, the markers dropped once the clause is cut ("while you drive to the car").
subordinate_markers: [while, whilst]

# Contractions and spelling variants rewritten before matching.
rewrites:
  "that's": that is
  "which's": which is
  "it's": it is
  "it'll": it will
  "they'll": they will
  "that'll": that will
  "there'll": there will
  "you'd": you would
  "they're": they are
  # how sharp a turn is: the map's turns are only left and right
  slightly left: left
  slightly right: right
  slight left: left
  slight right: right
  sharp left: left
  sharp right: right
  hard left: left
  hard right: right
  thats: that is
  # "its the first door": the possessive said for "it's" before what it is
  its the: it is the
  its a: it is a
  its on: it is on
  its at: it is at
  its in: it is in
  its right: it is right
  its just: it is just
  its next: it is next
  its across: it is across
  its behind: it is behind
  its past: it is past
  its straight: it is straight
  its located: it is located
  u ey: u turn
  uey: u turn
  u ie: u turn
  uie: u turn
  # a real word, but in directions a typo
  strait: straight
  "you'll": you will
  "i'd": i would
  "let's": let us
  "you're": you are
  "toward": towards
  thru: through
  metres: meters
  metre: meter
  "don't": do not
  dont: do not
  "doesn't": does not
  "shouldn't": should not
  "mustn't": must not
  "won't": will not
  "there's": there is
  "you've": you have
  lefthand: left hand
  righthand: right hand
  uturn: u turn
  fwd: forward
  "can't": can not
  cannot: can not
  # texting: "u" is the listener ("u turn" stays a U-turn), "ur" theirs
  u: you
  u turn: u turn
  ur: your
  ur at: you are at
  ur in: you are in
  ur on: you are on
  ur there: you are there
  # a clock position around the listener names a side ("on your 2 o'clock"); 12 and 6 name none
  1 o'clock: right
  2 o'clock: right
  3 o'clock: right
  4 o'clock: right
  5 o'clock: right
  one o'clock: right
  two o'clock: right
  three o'clock: right
  four o'clock: right
  five o'clock: right
  7 o'clock: left
  8 o'clock: left
  9 o'clock: left
  10 o'clock: left
  11 o'clock: left
  seven o'clock: left
  eight o'clock: left
  nine o'clock: left
  ten o'clock: left
  eleven o'clock: left
  at your 12 o'clock: straight ahead
  to your 12 o'clock: straight ahead
  towards your 12 o'clock: straight ahead
  your 12 o'clock: straight ahead
  on your 12 o'clock: straight ahead
  12 o'clock: straight ahead
  at your twelve o'clock: straight ahead
  on your twelve o'clock: straight ahead
  twelve o'clock: straight ahead

# Verb phrase → normalized verb (thesis Table 3.2).
verbs:
  turn right: turn right
  turn to the right: turn right
  turn to your right: turn right
  take a right: turn right
  take the right: turn right
  make a right: turn right
  hang a right: turn right
  bear right: turn right
  veer right: turn right
  go right: turn right
  keep right: turn right
  keep to the right: turn right
  stay right: turn right
  turn left: turn left
  turn to the left: turn left
  turn to your left: turn left
  take a left: turn left
  take the left: turn left
  make a left: turn left
  hang a left: turn left
  hang a louie: turn left
  hang a louey: turn left
  bear left: turn left
  veer left: turn left
  go left: turn left
  keep left: turn left
  keep to the left: turn left
  stay left: turn left
  turn around: turn around
  turn back: turn around
  make a 180: turn around
  do a 180: turn around
  make a u turn: turn around
  hang a u turn: turn around
  pull a u turn: turn around
  take a u turn: turn around
  do a u turn: turn around
  turn: turn
  rotate: turn
  rotate around: turn around
  spin around: turn around
  face: face
  facing: face
  turn to face: face
  looking down: face
  looking at: face
  look down: face
  look at: face
  look towards: face
  look to: face
  orient yourself towards: face
  orient yourself to: face
  orient yourself to face: face
  be facing: face
  be looking at: face
  be looking down: face
  go straight: go straight
  straight: go straight
  straight ahead: go straight
  go straight ahead: go straight
  go forward: go straight
  go ahead: go straight
  walk straight: go straight
  walk forward: go straight
  drive straight: go straight
  drive forward: go straight
  head straight: go straight
  move straight: go straight
  move forward: go straight
  continue straight: go straight
  continue forward: go straight
  keep going straight: go straight
  keep straight: go straight
  keep going forward: go straight
  keep walking straight: go straight
  keep walking forward: go straight
  continue straight ahead: go straight
  walk straight ahead: go straight
  head straight ahead: go straight
  move ahead: go straight
  step forward: go straight
  go: go
  go back: go
  walk: go
  walk back: go
  drive: go
  head: go
  head back: go
  move: go
  proceed: go
  continue: go
  keep going: go
  keep walking: go
  keep moving: go
  keep heading: go
  keep driving: go
  continue walking: go
  continue on: go
  carry on: go
  go on: go
  walk on: go
  travel: go
  navigate: go
  make your way: go
  make: go
  come: go
  get: go
  enter: go
  exit: go
  leave: go
  take: go
  approach: go
  reach: go
  find: go
  see: go
  hit: go
  pass: go
  cross: go
  follow: go
  keep an eye out for: go
  look out for: go
  look for: go
  watch for: go
  stop: go
  halt: go
  arrive: go
  going: go
  walking: go
  heading: go
  moving: go
  driving: go
  navigating: go
  traveling: go
  travelling: go
  proceeding: go
  passing: go
  crossing: go
  entering: go
  sneak: go
  creep: go
  tiptoe: go
  hurry: go
  hurry up: go
  rush: go
  run: go
  race: go
  dash: go
  sprint: go

# Verbs that say how to go as well (thesis Ch. 8 navigation modes).
verb_modes:
  sneak: covertly
  creep: covertly
  tiptoe: covertly
  hurry: quickly
  hurry up: quickly
  rush: quickly
  run: quickly
  race: quickly
  dash: quickly
  sprint: quickly

# Verbs that carry their spatial relation ("enter the kitchen" = go to the kitchen).
implied_relations:
  enter: to
  approach: to
  reach: to
  find: to
  get: to
  stop: to
  arrive: to
  halt: to
  see: to
  hit: to
  face: towards
  facing: towards
  turn to face: towards
  looking down: towards
  looking at: towards
  look down: towards
  look at: towards
  look towards: towards
  look to: towards
  orient yourself towards: towards
  orient yourself to: towards
  orient yourself to face: towards
  be facing: towards
  be looking at: towards
  be looking down: towards
  pass: past
  passing: past
  cross: through
  crossing: through
  entering: to
  follow: down
  keep an eye out for: to
  look out for: to
  look for: to
  watch for: to
  take: down
  exit: out of
  leave: out of

# Verbs after which a relation says where the robot ends up, as after a landmark
# ("stop by the fridge" = stop near it, not go past it).
stop_verbs: [stop, halt, arrive]

# Verbs that end a landmark phrase when a comma is missing ("go to the door turn left");
# multi-word verb phrases ("go straight") always do.
landmark_stop_verbs: [turn, go, walk, drive, proceed, take, hang, bear, veer, continue]

# When a clause names a landmark but no relation, this relation is meant.
default_relation: to

# Spatial relation phrase → normalized relation, after a verb or after a landmark.
relations:
  to: to
  up to: to
  over to: to
  down to: to
  into: to
  in to: to
  onto: to
  towards: towards
  in the direction of: towards
  past: past
  through: through
  near: near
  close to: near
  nearby: near
  behind: behind
  in back of: behind
  in front of: in front of
  to the front of: in front of
  at the front of: in front of
  to the back of: behind
  at the back of: behind
  in the back of: behind
  next to: next to
  beside: next to
  besides: next to
  alongside: next to
  across from: across from
  across the street from: across from
  across the hall from: across from
  opposite: across from
  opposite to: across from
  opposite from: across from
  at the end of: at the end of
  at the far end of: at the end of
  at the very end of: at the end of
  down: down
  along: down
  after: after
  beyond: after
  nearest: nearest
  nearest to: nearest
  closest to: nearest
  closest: nearest
  left of: left of
  to the left of: left of
  on the left of: left of
  right of: right of
  to the right of: right of
  on the right of: right of
  on the left side of: left of
  to the left side of: left of
  on the right side of: right of
  to the right side of: right of
  until you see: to
  until you reach: to
  until you get to: to
  until you hit: to
  till you see: to
  till you reach: to
  till you get to: to
  till you hit: to
  until you come to: to
  till you come to: to
  until you arrive at: to
  till you arrive at: to
  til you see: to
  til you reach: to
  til you get to: to
  til you hit: to
  til you come to: to
  til: to
  until: to
  till: to
  # what the robot will find there ("..., where you will find the lab"; "you will see the kitchen")
  where you will find: to
  where you will see: to
  where you find: to
  where you see: to
  you will find: to
  you will see: to
  in: in
  inside: in
  inside of: in
  within: in

# Overrides of `relations` where a phrase means something else after a landmark
# ("the door past the kitchen" = the door after the kitchen; "the box by the door").
nav_relations:
  past: after
  by: near
  at: near
  "on": "on"
  with: with
  has: with
  have: with
  having: with

# Overrides of `relations` after a verb ("go by the kitchen" = go past it).
path_relations:
  by: past
  in: to
  inside: to
  inside of: to
  up: down
  out: out of
  out of: out of
  # "walk on Main Street", "go across the lobby"
  "on": down
  across: through

# "the end of X" after a relation that goes to it ("to", "until you reach") is the
# relation "at the end of"; "the end" of nothing named is no landmark.
end_of: [end of, very end of, far end of, other end of]
end_words: [end, ends]
# Words that go with an end word ("until it dead-ends").
end_modifiers: [dead]
# Relations that follow a hall or floor along: "it" in "until it ends" is the last one followed
# ("go down the hall, cross the intersection, and keep going until it ends").
followed_relations: [down]
# "until the hall ends" / "when the hall ends": the relation or precondition that takes
# its place before "the end of the hall".
ends_openers:
  until: until the end of
  till: until the end of
  when: at the end of
  where: at the end of
  once: at the end of

# Relations that only constrain the path, never a landmark's place: after a landmark they
# start a new clause with verb `go` ("head down the hall to the lab").
path_only_relations: [to, towards, through, past]
# Relations that traverse their landmark: after one, "past X" goes on along the path
# ("walk down the hall past the bathrooms") rather than placing the hall after X.
traversal_relations: [down, through, past]

# Phrases that make a clause a precondition of the next one ("at the elevator, turn left",
# "turn left when you reach the kitchen" = go to the elevator, then turn left).
preconditions:
  at: to
  when you reach: to
  when you get to: to
  when you see: to
  when you arrive at: to
  when you come to: to
  once you reach: to
  once you get to: to
  once you see: to
  once you hit: to
  when you come out of: out of
  once you come out of: out of
  when you get out of: out of
  when you get off: out of
  once you get off: out of
  as you get off: out of
  once you get out of: out of
  when you exit: out of
  once you exit: out of
  once you are at: to
  when you are at: to
  once you are in: to
  when you are in: to
  once you are on: to
  when you hit: to
  once you come to: to
  once you arrive at: to
  once at: to
  as soon as you see: to
  after you pass: past
  once you pass: past
  when you pass: past
  after passing: past
  after: past
  at the end of: at the end of
  at the far end of: at the end of
  at the very end of: at the end of

# Preconditions only at the start of a clause ("in the hall with the fish picture, turn left").
opening_preconditions:
  in: to
  inside: to
  once in: to

# Words that open a relative clause on a landmark ("the door that is after the whiteboard").
relative_markers:
  - that is located
  - which is located
  - that is
  - which is
  - that are
  - which are
  - who is
  - located
  - situated
  - that
  - which

# Sides after a landmark ("the first door on your left"): the side of the path it is on.
side_phrases:
  on your left: left
  on your right: right
  on the left: left
  on the right: right
  to your left: left
  to your right: right
  to the left: left
  to the right: right
  at your left: left
  at your right: right
  on the left side: left
  on the right side: right
  on your left side: left
  on your right side: right
  to your left side: left
  to your right side: right
  on the left hand side: left
  on the right hand side: right
  on your left hand side: left
  on your right hand side: right
  on the lefthand side: left
  on the righthand side: right
# The same before the noun ("the left door").
side_adjectives:
  left: left
  right: right
  left hand: left
  right hand: right
# A landmark phrase that names a turn, not a thing ("take the second left").
turn_words:
  left: turn left
  right: turn right
  left turn: turn left
  right turn: turn right

# Words that make a clause a description ("the bathroom is on your left", "the lab is the
# second door"): the robot goes to what is described.
copulas: [is, are, will be, should be, would be, is going to be, is located, are located, will be located, lies,
          sits, stands, is situated, be]
# After a copula: words that only stress ("it is right next to the sofa") and predicates
# that place nothing ("the printer is right there").
intensifiers: [right, just, directly]
at_hand: [there, here, ahead, straight ahead, in front of you]
# Noun phrases that name the listener, never a landmark ("in front of you").
listener_words: [you, yourself]
# Noun phrases that stand for the landmark said last ("go through it", "the second one").
anaphora: [it, them, one, ones, this one, that one]

# Determiners and quantifiers stripped from landmark phrases.
determiners: [the, a, an, this, that, these, those, your, my, our, its, some, any, another, other, each, every,
              very, far]

# Numbers (spelled out or digits; "twenty five" adds up).
numbers:
  one: 1
  two: 2
  three: 3
  four: 4
  five: 5
  six: 6
  seven: 7
  eight: 8
  nine: 9
  ten: 10
  eleven: 11
  twelve: 12
  thirteen: 13
  fourteen: 14
  fifteen: 15
  sixteen: 16
  seventeen: 17
  eighteen: 18
  nineteen: 19
  twenty: 20
  thirty: 30
  forty: 40
  fifty: 50
  sixty: 60
  seventy: 70
  eighty: 80
  ninety: 90
  a hundred: 100
  one hundred: 100
  hundred: 100
  a couple of: 2
  a couple: 2
  couple of: 2
  a pair of: 2
  a few: 3
  a dozen: 12
# Tens that a following unit number adds to ("twenty five" = 25).
tens: [twenty, thirty, forty, fifty, sixty, seventy, eighty, ninety]
# Ordinals; digits with st/nd/rd/th ("3rd") are read the same way. "next" is the first met
# from where the clause starts; "last" and "final" are -1 (docs/contracts.md).
ordinals:
  first: 1
  second: 2
  third: 3
  fourth: 4
  fifth: 5
  sixth: 6
  seventh: 7
  eighth: 8
  ninth: 9
  tenth: 10
  eleventh: 11
  twelfth: 12
  next: 1
  immediate: 1
  last: -1
  final: -1
  very last: -1
# "turn left twice" repeats a clause; more repeats than this are refused as a likely typo.
repeats:
  once: 1
  twice: 2
  thrice: 3
max_repeats: 4
# Distances: a number and a unit ("5 meters", "ten feet", "two blocks"): metric ones in
# metres (unit m, value times the factor), counted ones as counts of what is passed
# (docs/contracts.md). "a"/"an" counts 1 before a unit that is never a landmark.
distance_units:
  meter: [m, 1.0]
  meters: [m, 1.0]
  m: [m, 1.0]
  kilometer: [m, 1000.0]
  kilometers: [m, 1000.0]
  km: [m, 1000.0]
  foot: [m, 0.3048]
  feet: [m, 0.3048]
  ft: [m, 0.3048]
  mile: [m, 1609.34]
  miles: [m, 1609.34]
  yard: [m, 0.9144]
  yards: [m, 0.9144]
  yd: [m, 0.9144]
  yds: [m, 0.9144]
  step: [m, 0.75]      # a walking step
  steps: [m, 0.75]
  pace: [m, 0.75]
  paces: [m, 0.75]
  block: [block, 1]
  blocks: [block, 1]
  segment: [segment, 1]
  segments: [segment, 1]
  alley: [segment, 1]
  alleys: [segment, 1]
  intersection: [intersection, 1]
  intersections: [intersection, 1]
  junction: [intersection, 1]
  junctions: [intersection, 1]
  corner: [intersection, 1]
  corners: [intersection, 1]
  hall: [hall, 1]
  halls: [hall, 1]
  hallway: [hall, 1]
  hallways: [hall, 1]
  corridor: [hall, 1]
  corridors: [hall, 1]
  door: [door, 1]
  doors: [door, 1]
  doorway: [door, 1]
  doorways: [door, 1]
  place: [place, 1]
  places: [place, 1]
  spot: [place, 1]
  spots: [place, 1]
# Counted units that are also landmarks: after one of these words a count names the N-th
# landmark passed ("go past two doors"), not a distance.
landmark_units: [intersection, hall, door, place]
counted_after: [past, through, by, after, beyond, pass, passing, cross, crossing]
# Words before and after a distance that belong to it ("for about 10 feet", "two doors down").
distance_before: [for, about, around, approximately, roughly, some, like, maybe, nearly, almost, another, over,
                  down, along, up, only, an additional, additional, further]
distance_after: [more, further, farther, or so, away]
distance_between: [more, additional, extra, further]
distance_after_at_end: [down, over, up, along]
# Turning by an angle: the words are dropped, 180 of them turn around.
degree_words: [degree, degrees, deg]
around_degrees: 180

# Head words that name a region rather than an object (thesis §5.2: "kitchen down the hallway").
region_words:
  - floor
  - carpet
  - rug
  - tile
  - tiles
  - road
  - street
  - path
  - sidewalk
  - alley
  - aisle
  - grass
  - lawn
  - field
  - kitchen
  - kitchenette
  - hallway
  - hall
  - corridor
  - passage
  - office
  - lab
  - laboratory
  - bathroom
  - restroom
  - washroom
  - lobby
  - room
  - lounge
  - foyer
  - atrium
  - cafeteria
  - library
  - classroom
  - bedroom
  - garage
  - intersection
  - junction
  - area
  - wing
  - space
  - entrance
  - entryway

# Navigation modes (thesis Ch. 8): phrases anywhere in a clause, dropped from it.
modes:
  quickly: quickly
  quick: quickly
  fast: quickly
  rapidly: quickly
  swiftly: quickly
  hurriedly: quickly
  speedily: quickly
  in a hurry: quickly
  asap: quickly
  as fast as you can: quickly
  as fast as possible: quickly
  as quickly as you can: quickly
  as quickly as possible: quickly
  as soon as possible: quickly
  at full speed: quickly
  at top speed: quickly
  be quick: quickly
  covertly: covertly
  stealthily: covertly
  sneakily: covertly
  secretly: covertly
  quietly: covertly
  silently: covertly
  discreetly: covertly
  unseen: covertly
  undetected: covertly
  without being seen: covertly
  without being noticed: covertly
  without being detected: covertly
  without being spotted: covertly
  out of sight: covertly
  stay out of sight: covertly
  staying out of sight: covertly
  keep out of sight: covertly
  keeping out of sight: covertly
  stay hidden: covertly
  staying hidden: covertly
  be quiet: covertly
  carefully: carefully
  cautiously: carefully
  slowly: carefully
  gently: carefully
  with care: carefully
  be careful: carefully

# Path constraints (thesis Ch. 8 action constraints; docs/contracts.md). A negation before
# a verb, "avoid" or "without" says what the path must not do; its relation is the one said,
# else the verb's own, else "near".
negations: [do not, do not ever, never, not, you should not, you must not, please do not]
avoid_words: [avoid, avoiding, steer clear of, steering clear of]
keep_verbs: [stay, keep, remain, stick, staying, keeping, remaining, sticking]
# Relations of an avoided path ("don't go into", "without going past").
avoided_relations:
  into: into
  in: into
  in to: into
  inside: into
  to: into
  onto: into
  "on": into
  through: through
  across: through
  down: through
  along: along
  past: past
  by: past
  beyond: past
  near: near
  close to: near
  next to: near
  around: around
  behind: behind
# The relation a verb gives its object when it is avoided ("never enter the lab").
constraint_verbs:
  enter: into
  entering: into
  visit: into
  visiting: into
  pass: past
  passing: past
  cross: through
  crossing: through
  take: through
  taking: through
  use: through
  using: through
  approach: near
  approaching: near
  touch: near
  touching: near
  go: null
  going: null
  turn: null
  turning: null
  walk: null
  walking: null
  drive: null
  driving: null
  head: null
  heading: null
  move: null
  moving: null
  run: null
  running: null
  travel: null
  traveling: null
  step: null
  stepping: null
# After "stay"/"keep": [relation, avoided?].
keep_relations:
  to the left of: [left of, false]
  left of: [left of, false]
  on the left of: [left of, false]
  on the left side of: [left of, false]
  to the left side of: [left of, false]
  to the right of: [right of, false]
  right of: [right of, false]
  on the right of: [right of, false]
  on the right side of: [right of, false]
  to the right side of: [right of, false]
  away from: [near, true]
  clear of: [near, true]
  out of: [into, true]
  "off": [into, true]
  close to: [near, false]
  near: [near, false]
  next to: [near, false]
  by: [near, false]
  along: [along, false]
  alongside: [along, false]
  "on": ["on", false]
  in: [in, false]
  inside: [in, false]
  within: [in, false]
  behind: [behind, false]
  in front of: [in front of, false]
# Relations that only constrain the path, wherever they stand ("go around the building to
# the car"); "along" only with an object (along a region is "down" it).
constraint_relations:
  around: around
  round: around
  via: through
  using: through
  by way of: through
  along: along
  alongside: along
# Verbs that are a constraint themselves ("hug the wall").
constraint_verbs_positive:
  hug: along
  hugging: along
# "keep X on your left" / "with X on your left": the path passes X on the other side.
side_keepers: [keep, keeping, with, having]
# The side a constraint relation puts the path on.
constraint_sides:
  left of: left
  right of: right

# Behavior inference (§5.2): the constraint kind each relation places on the path.
constraint_kinds:
  to: goal
  towards: heading
  past: path
  through: path
  down: path
  near: goal
  behind: goal
  in front of: goal
  next to: goal
  across from: goal
  at the end of: goal
  after: path
  nearest: goal
  left of: goal
  right of: goal
  in: goal
# Where a turn with no landmark leaves the robot facing (the SDC's heading).
turn_headings:
  turn left: left
  turn right: right
  turn around: back
# Heading a verb itself imposes (no landmark needed), for the behaviors.
verb_headings:
  turn right: right
  turn left: left
  turn around: around
  go straight: straight

# Direction length bounds (characters).
max_chars: 2000

# Grounding similarity from WordNet (§5.3 grounding; language/word_similarity.py).
similarity:
  # Noun senses per word compared (most frequent first): more admits rare senses
  # ("lift" as a ski tow) that make unrelated pairs look related.
  max_senses: 4
  # Weights of the scalar relatedness score over the feature vector (names as in
  # language.similarity.SIMILARITY_FEATURES); the score is the weighted maximum.
  score_weights:
    exact: 1.0
    lemma: 1.0
    synonym: 0.95
    hypernymy: 0.85
    part_whole: 0.8
    gloss_mention: 0.75
    compound: 0.7
    wup: 0.6
    path: 0.6
    gloss_overlap: 0.5
    char: 0.4

# What a later utterance does to the running command (thesis §5.1, §9.3; language/utterance.py).
utterances:
  # Said before the point, never the point: "no, the other hydrant", "oh and it's behind the cone".
  interjections: ["no", nope, oh, ah, hey, wait, sorry, oops, um, uh, hmm, well, actually, okay, ok, also, and,
                  so, please, robot, by the way, i mean, hold on, "no no"]
  # The whole utterance halts the robot at once.
  stop: [stop, halt, freeze, wait, hold on, hold it, stay, stop here, stop now, stop there, stop right there,
         stop right here, stay there, stay here, stop moving, stop the robot, that is enough, enough]
  # The whole utterance sends the robot back the way it came (a landmark after it makes it a command).
  back: [go back, come back, head back, move back, back up, go back the way you came, go back where you came from,
         return, go back to where you were, go back please]
  # Alone, they reject what the robot heads to ("no!", "wrong").
  refusals: ["no", nope, wrong, not there, not here, not that way, wrong way, not that, not this, not it, not quite]
  # What makes a clause a correction, and what it rejects follows them: "not that hallway", "the
  # other hydrant", "the wrong door", "that is not it".
  reject_markers: [not, wrong, other]
  # Before a marker only these may be said for the clause to be a correction ("do not go into the
  # kitchen" is a command: its "not" negates a verb).
  reject_openers: [it is, that is, this is, they are, those are, these are, you are going to, "you are at",
                   you are heading to, you picked, you chose]
  # Words after a marker that point, not name: the rejected thing is what the robot heads to.
  pointers: [one, ones, it, there, here, way, thing, place, that, this, the, a, an, quite, right, correct, yet]
  # Where a rejected noun phrase ends ("not the hydrant near the cone" rejects the hydrant).
  phrase_ends: [near, by, behind, beside, next, on, in, at, to, of, with, which, that, but, please, left, right,
                past, through, towards, from, in front]
  # Subjects that stand for the running clause's landmark in an addition ("it is behind the cone").
  pronouns: [it, that, this, the goal, the place, the target, the thing, they]
