# Simulated robot (bridge.sim): defaults a world file may override, and generator
# parameters. Distances in metres, angles in degrees unless named *_rad.

sensor:                # used for any field a world's `sensor` leaves out
  range: 5.0           # object detection range (thesis §7.4 varies it 2-20 m)
  fov_deg: 120.0       # camera field of view (wheelchair: three cameras, 120°, thesis §7.3)
  place_range: null    # range for free-space places (LIDAR, all around); null: same as range
  min_range: 0.3       # nothing nearer than this is detected: a camera does not see under its own nose

noise:                 # sigma = base + per_m * metres (+ per_rad * radians turned, for dtheta)
  odometry:
    base: [0.005, 0.005, 0.002]
    per_m: [0.03, 0.03, 0.01]
    per_rad: 0.03
  detection:
    base: [0.05, 0.05]
    per_m: [0.02, 0.02]
  faults:              # the object detector's faults (bridge/detection.py); all zero: a perfect detector
    miss_rate: 0.0     # mean p(miss) of an object the camera could see (more far away and at the fov's edge)
    range_gain: 1.0    # p(miss) at full range is (1 + range_gain) times that under the robot's nose
    edge_gain: 1.0     # ... and at the fov's edge (1 + edge_gain) times that straight ahead
    false_rate: 0.0    # false detections per observation (Poisson mean), at spots with nothing
    false_labels: null # labels they carry, uniformly; null: the labels of the world's objects
    confusion: {}      # {true label: {reported label: probability}}: a cone seen as a barrel

detector:              # how the simulator draws the faults above (bridge/sim/detector.py)
  false_clearance: 1.0 # a false detection lands at least this far from every real object
  false_tries: 20      # spots drawn for one false detection before it is given up

motion:                # the simulated clock that stamps observations
  speed: 0.5           # m/s
  turn_rate: 0.8       # rad/s

places:
  clearance: 0.3       # lattice points closer than this to a wall or footprint are not free
  edge_clearance: 0.2  # an edge this close to a wall is not passable
  neighbors: 8         # lattice connectivity: 4 or 8

occluders:
  sample: 0.25         # wall portions are reported at this resolution

peer:
  republish_s: 1.0     # idle republish period of the latest observation (docs/contracts.md)

generators:
  hydrant-cone:        # thesis Tables 7.2/7.4: an open room with hydrants and cones
    room: [12.0, 12.0]           # length (x, away from the start) and width (y)
    spacing: 1.0                 # place lattice
    start_margin: 0.5            # start this far from the near wall, facing into the room
    wall_margin: 0.8             # objects keep this far from walls
    min_separation: 1.5          # between any two objects
    min_start_distance: 3.0      # objects this far from the start at least
    behind:                      # "behind the cone" as seen from the start
      distance: [1.0, 2.5]       # hydrant beyond the cone
      max_angle_deg: 20.0        # off the start→cone ray
      others_min_angle_deg: 45.0 # other hydrants stay clearly not behind any cone
    nearest_margin: 1.0          # the goal hydrant is this much nearer to a cone than the others
    fov_deg: 120.0
    max_tries: 2000
  office-kitchen:      # thesis Table 7.5: office (start), hallway, kitchen down the hallway
    hallway_length: [12, 16]     # whole metres (the thesis kitchen is ~13 m from the office)
    hallway_width: 3
    room_depth: [4, 6]
    room_width: [4, 6]
    door_width: 1.2
    sensor_range: 5.0
    fov_deg: 120.0
    spacing: 1.0
    other_rooms: [office, lab, conference room, elevator lobby, bathroom]
  office-floor:        # thesis §4.5 / §6.3: office floors with corridors, rooms, doors, landmarks
    size: [[30, 40], [20, 28]]   # cells (1 m) along x and y
    corridor_width: 2
    horizontal_corridors: [1, 2]
    vertical_corridors: [2, 3]
    min_block: 5                 # rooms between corridors are at least this deep
    split_depth: 10              # a block this deep and open on both sides holds two rows of rooms
    room_width: [4, 7]
    sensor_range: 5.0
    fov_deg: 120.0
    rooms:                       # how many of each room kind per floor; the rest are offices
      kitchen: [1, 1]
      bathroom: [1, 2]
      lounge: [1, 1]
      conference room: [1, 2]
      copy room: [0, 1]
      lab: [0, 2]
    furniture:                   # objects in rooms, by room label
      kitchen: [refrigerator, microwave, table]
      office: [desk, cabinet]
      lounge: [couch, couch, table]
      conference room: [table, whiteboard]
      copy room: [copier, printer]
      lab: [table, cabinet, whiteboard]
      bathroom: []
    corridor_objects:            # per floor: [min, max] instances along corridor walls
      water fountain: [1, 2]
      trash can: [1, 3]
      whiteboard: [1, 2]
      mailbox: [0, 1]
      tank: [0, 1]
      phone: [0, 1]
      cabinet: [0, 2]
      copier: [0, 1]
      elevator: [1, 2]
      stairs: [1, 2]
      couch: [0, 1]
    windows: [2, 4]              # on the outer walls at corridor ends and in rooms
  floor-directions:    # the corpus of directions over an office floor (docs/contracts.md, world and corpus files)
    sdcs: [0.15, 0.3, 0.3, 0.15, 0.1]  # probability of 1..5 SDCs per direction
    clause_weights: {to: 5, past: 2, turn: 0.8, through: 0.8, region: 1.5, after: 1.5}
    route_length: [3.0, 25.0]    # m per clause
    clear_ratio: 1.5             # a landmark is unambiguous if the next of its label is this much farther
    near_radius: 3.0             # "the door near the X": X within this of the door
    pass_distance: 1.5           # a route passes a landmark when it comes this close
    beyond: [2, 3]               # places travelled beyond a landmark one goes past
    turn_steps: [2, 4]
    max_tries: 60
    synonyms:                    # world label → words a direction may use (thesis Appendix A)
      couch: [couch, sofa, seats]
      copier: [copier, photocopier]
      refrigerator: [fridge, refrigerator]
      trash can: [trash, trashcan, trash can]
      water fountain: [water fountain, fountain]
      stairs: [stairs, stair, staircase]
      cabinet: [cabinet, cabinets]
      hallway: [hall, hallway]
    verbs:
      to: [go to, walk to, head to, go towards, walk towards]
      straight: [go straight to, go straight towards, walk straight to]
      left: [turn left to, turn left towards]
      right: [turn right to, turn right towards]
      past: [go past, walk past, go straight past, continue past]
      through: [go through]
      region: [go to, go into, walk into]
  hallways:            # corridor networks whose floors, pictures and furniture name the halls
    grid: [[4, 6], [3, 5]]       # junction columns (x) and rows (y)
    spacing: [5, 9]              # whole metres between neighbouring junction lines, drawn per line
    corridor_width: 2.0
    drop_junctions: 0.12         # chance a grid junction is left out (never disconnecting the rest)
    main_halls: [1, 2]           # rows or columns kept as one long straight hall
    extra_corridors: 0.5         # chance a grid edge outside the spanning tree is a corridor too
    floor_change: 0.3            # chance a straight hall changes floor at an intersection (or corner)
    place_spacing: 1.5           # m between places along a corridor (rounded to divide it evenly)
    floors: [blue tile floor, brick floor, grass carpet, wood floor, concrete floor, flower carpet,
             yellow tile floor, black stone floor]
    pictures: [fish, eiffel tower, butterfly, flower, horse, lighthouse, sailboat, mountain]
    furniture: [chair, sofa, lamp, coat rack, easel, stool, bench, plant]
    furnished_junctions: 0.4     # chance a dead end, corner or intersection has a piece of furniture
    end_pictures: 0.3            # chance a dead end or intersection has a picture on a closed side
    corridor_pictures: 0.4       # chance a corridor between two junctions has a picture on a wall
    doors: [0, 2]                # doors along each corridor between two junctions
    sensor_range: 5.0
    fov_deg: 120.0
  hallway-directions:  # directions over a hallway world as people write them (docs/contracts.md, corpus)
    clauses: [0.15, 0.25, 0.3, 0.2, 0.1]   # probability of 1..5 movement clauses per direction
    clause_weights: {end_of_hall: 1.5, nth_turn: 1.5, nth_intersection: 1.0, count_segments: 1.2, metres: 0.5,
                     turn: 1.2, floor_turn: 1.0, follow_floor: 1.2, until_floor: 0.6, picture_turn: 1.0,
                     go_to: 1.2, go_past: 0.6, nth_door: 0.7, face_hall: 0.4}
    negation: 0.3                # chance a straight clause also says which side hall not to take
    redundancy: 0.15             # chance a clause is followed by a remark that adds nothing new
    face_at_end: 0.3             # chance a direction ends by facing something near its end (or a hall)
    face_within: 3.0             # m: "face the X" names only something this near and in sight
    mistakes: {swap_side: 0.05, off_by_one: 0.05}   # per clause: left/right swapped, a count off by one
    max_tries: 40
    synonyms:                    # world label → words a direction may use
      sofa: [sofa, couch]
      coat rack: [coat rack, hat rack, coatrack]
      stool: [stool, barstool]
      lamp: [lamp, floor lamp]
      plant: [plant, potted plant]
      easel: [easel]
      chair: [chair]
      bench: [bench]
    floors:                      # floor label → adjectives before "hall", nouns after "the hall with the"
      blue tile floor: {adjectives: [blue-tiled, blue tile, blue], nouns: [blue tiles, blue tile floor, blue tile]}
      brick floor: {adjectives: [brick, bricked], nouns: [brick floor, bricks, brick]}
      grass carpet: {adjectives: [grassy, grass, green carpeted], nouns: [grass carpet, grassy carpet, green carpet]}
      wood floor: {adjectives: [wooden, wood, wood-floored], nouns: [wood floor, wooden floor, wood]}
      concrete floor: {adjectives: [concrete, cement, gray concrete], nouns: [concrete floor, concrete, cement floor]}
      flower carpet: {adjectives: [flowered, flower-carpeted, flowery], nouns: [flower carpet, flowered carpet, flowers]}
      yellow tile floor: {adjectives: [yellow-tiled, yellow tile, yellow], nouns: [yellow tiles, yellow tile floor]}
      black stone floor: {adjectives: [black stone, stone, dark stone], nouns: [black stone floor, black stones, stone floor]}
  town:                # thesis Ch. 8: an outdoor town of buildings, cars and street objects
    size: [44.0, 44.0]           # x (away from the start) by y, metres
    start_area: 6.0              # open concrete apron at x < this, the robot at its middle
    main_building: [[6.0, 9.0], [5.0, 8.0]]   # x and y extent ranges of the building ahead
    main_x: [15.0, 19.0]         # its centre's x
    main_y: 3.0                  # its centre's |y| at most
    side_building: [[5.0, 7.0], [4.0, 6.0]]   # the building behind the car
    l_shaped: 0.5                # chance a building is L-shaped (a corner cut out)
    car: [4.2, 1.8]              # footprint length and width
    car_offset: [5.5, 7.5]       # |y| of the car beside the route
    behind_gap: [2.0, 3.0]       # a thing "behind" or "left of" another: this far past its edge
    object_clearance: 1.5        # objects keep this far from buildings and each other
    spacing: 1.5                 # place lattice (a town is large: 1.5 m keeps sensing cheap)
    sensor_range: 12.0           # outdoors a camera sees a building across the street
    fov_deg: 180.0
    terrain: [grass, asphalt, concrete]
    terrain_tiles: [4, 3]        # x by y tiles beyond the start area, each one terrain
    max_tries: 200
    plaza_edge: 8.0              # the plaza (open area under watch) lies this far off the route's axis, away from the car
    cover_buildings: 6           # smaller buildings on the open ground: somewhere to go covertly
    cover_size: [[3.0, 6.0], [3.0, 6.0]]   # their x and y extent ranges
    cover_street: 3.0            # m each keeps from every other footprint and street object
    cover_tries: 300             # random placements tried per town
