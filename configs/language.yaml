# Language tables (thesis §3.1 SDCs, §5.1 extended SDCs, §5.2 annotations and behaviors).
# Everything the parser knows about English phrasing is here, as data. Phrases are
# lower-case token sequences; matching is longest-first. Keys map to the normalized term.

# Words dropped wherever they stand in a clause.
filler_words: [please, kindly, just, simply, now, okay, ok, so, also, hey, um, uh, again, quickly, slowly,
               carefully, immediately, directly]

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

# Phrases dropped at the end of a clause.
filler_suffixes: [thanks, thank you, for me, if you can, if you could]

# Clause separators besides , ; . ! ? (thesis §3.1: directions are sequential).
clause_separators: [and then, then, and, after that, afterwards]

# Contractions and spelling variants rewritten before matching.
rewrites:
  "that's": that is
  "which's": which is
  "it's": it is
  "you'll": you will
  "i'd": i would
  "let's": let us
  "you're": you are
  "toward": towards
  thru: through
  metres: meters
  metre: meter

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
  turn left: turn left
  turn to the left: turn left
  turn to your left: turn left
  take a left: turn left
  take the left: turn left
  make a left: turn left
  hang a left: turn left
  bear left: turn left
  veer left: turn left
  go left: turn left
  turn around: turn around
  turn back: turn around
  make a u turn: turn around
  do a u turn: turn around
  turn: turn
  face: turn
  go straight: go straight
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
  travel: go
  navigate: go
  come: go
  get: go
  enter: go
  approach: go
  reach: go
  find: go
  pass: go
  cross: go
  follow: go
  stop: go
  arrive: go

# Verbs that carry their spatial relation ("enter the kitchen" = go to the kitchen).
implied_relations:
  enter: to
  approach: to
  reach: to
  find: to
  get: to
  stop: to
  arrive: to
  face: towards
  pass: past
  cross: through
  follow: down

# Verbs that end a landmark phrase when a comma is missing ("go to the door turn left");
# multi-word verb phrases ("go straight") always do.
landmark_stop_verbs: [turn, go, walk, drive, proceed]

# When a clause names a landmark but no relation, this relation is meant.
default_relation: to

# Spatial relation phrase → normalized relation, after a verb or after a landmark.
relations:
  to: to
  up to: to
  over to: to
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
  next to: next to
  beside: next to
  besides: next to
  alongside: next to
  across from: across from
  opposite: across from
  opposite to: across from
  opposite from: across from
  at the end of: at the end of
  at the far end of: at the end of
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
  until you see: to
  until you reach: to
  until you get to: to
  until you hit: to
  till you see: to
  till you reach: to
  until: to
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

# Overrides of `relations` after a verb ("go by the kitchen" = go past it).
path_relations:
  by: past
  in: to
  inside: to
  inside of: to

# Relations that only constrain the path, never a landmark's place: after a landmark they
# start a new clause with verb `go` ("head down the hall to the lab").
path_only_relations: [to, towards, through, past]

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
  once at: to
  as soon as you see: to
  after you pass: past
  once you pass: past
  when you pass: past
  after passing: past
  after: past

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

# Sides after a landmark ("the first door on your left"): an SDC cannot hold them yet;
# dropped with a warning rather than glued onto the landmark.
side_phrases:
  - on your left
  - on your right
  - on the left
  - on the right
  - to your left
  - to your right
  - on the left side
  - on the right side
  - on your left side
  - on your right side
  - on the left hand side
  - on the right hand side

# Determiners and quantifiers stripped from landmark phrases.
determiners: [the, a, an, this, that, these, those, your, my, our, its, some, any, another, other, each, every, one]

# Numbers (spelled out or digits are handled the same way).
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
  a couple of: 2
  a few: 3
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
  next: 1
  last: -1
# "turn left twice" repeats a clause; more repeats than this are refused as a likely typo.
repeats:
  once: 1
  twice: 2
  thrice: 3
max_repeats: 4
# Distances ("go three meters forward") are not part of an SDC: dropped with a warning.
distance_units: [meter, meters, m, foot, feet, ft, step, steps, yard, yards, block, blocks]

# Head words that name a region rather than an object (thesis §5.2: "kitchen down the hallway").
region_words:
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
# Heading a verb itself imposes (no landmark needed).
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
