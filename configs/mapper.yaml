# Mapper parameters (thesis §5.3, §6.3). Units: metres, radians, probabilities.
# Every value here can be overridden by a flag (--particles) or a dict passed to Mapper(config=...).

particles: 50                 # map particles (Eq. 5.9)
alpha: 1.0                    # Dirichlet/CRP concentration for an entity annotation (§5.3)
ground_alpha: 0.1             # CRP concentration for a relation's ground: a landmark the speaker
                              # expects the listener to find, hypothesized only "if necessary" (§5.3)
resample_ess_fraction: 0.5    # systematic resampling when ESS < fraction * particles

noise:
  prior_pose_sigma: [0.001, 0.001, 0.001]   # X(0) anchors the map frame at the start pose
  region_centroid_sigma: [1.0, 1.0]         # a region's centroid as measured from its extent (robot frame)
  hypothesis_sigma: 0.5                     # sd of the one sampled constraint that hangs a hypothesized node
  isam_relinearize_threshold: 0.01
  covariance_refresh: 10                    # every N updates all landmark marginals are recomputed; in
                                            # between, only those measured (a marginal's cost grows with the chain)

keyframes:                      # bounded growth on long runs (§3.2 places; mapper/filter.py _keyframe)
  radius: 1.0                   # metres; > 0: the robot stays on an existing keyframe this close (0: a pose per observation)
  angle: 0.8                    # radians: ... whose heading is this close
  max_views: 3                  # detection factors per (keyframe, landmark); more add no factor

association:
  gate_chi2: 9.21               # Mahalanobis gate, 2 dof, 99 %
  new_object_density: 0.01      # per m^2: likelihood of a detection that is a new, unmapped object
  min_range: 0.05               # a detection closer than this has no bearing: rejected

negative_information:
  miss_likelihood: 0.08         # p(no detection | hypothesized object in range, fov, line of sight)
  region_miss_likelihood: 0.2   # a hypothesized region of another label where the robot stands
  prune_floor: 0.01             # a hypothesized node whose existence drops below this is pruned
  region_overlap_likelihood: 0.1  # a new region lying over regions already traversed (§5.3) ...
  region_overlap_fraction: 0.5    # ... by at least this share of its extent

# What the robot's object detector gets wrong (bridge/detection.py; docs/contracts.md, "The
# detector model"), the same model the simulator draws its faults from. Every rate zero is a
# perfect detector: association and negative information as in §5.3 alone. Give a robot's
# characterization here (or `langmap bench perception` does) and the mapper expects its misses,
# false detections and wrong labels.
detector:
  miss_rate: 0.0                # mean p(miss) of an object in the footprint, more far away and at the fov's edge
  range_gain: 1.0               # p(miss) at full range is (1 + range_gain) times that under the robot's nose
  edge_gain: 1.0                # ... and at the edge of the fov (1 + edge_gain) times that straight ahead
  min_range: 0.3                # nothing nearer than this is detected (its miss costs nothing)
  false_rate: 0.0               # false detections per observation ...
  false_labels: []              # ... carrying one of these labels, uniformly
  confusion: {}                 # {true label: {reported label: probability}}

placement:
  max_tries: 40                 # samples per new node before the proposal gives up
  reject_likelihood: 0.01       # weight factor when every sample landed in observed space
  # a new entity with no ground: relative to the robot at utterance time, robot frame
  unanchored:
    object: {mean: [5.0, 0.0], cov: [[6.0, 0.0], [0.0, 9.0]]}
    region: {mean: [8.0, 0.0], cov: [[12.0, 0.0], [0.0, 16.0]]}

persistence:                    # langmap mapper --state-dir DIR (crash safety, mapper/persist.py)
  snapshot_every: 500           # journal records between snapshots: a restart replays at most this many
  fsync_every: 64               # a power cut loses at most this many accepted inputs,
  fsync_interval: 0.2           # or those of the last this-many seconds (plus 0.1 s when input pauses)

load:                           # when input outruns the filter (mapper/inbox.py)
  queue_depth: 10000            # raw samples waiting before the queue compacts itself (coalesces odometry)
  coalesce_backlog: 16          # samples waiting at once that make a backlog: consecutive observations merge
  overloaded_after: 1.0         # seconds the oldest input may wait before status says "overloaded"

limits:                         # sane sizes for one message (bad input is rejected, not clipped)
  detections: 500
  entities: 64
  relations: 64
  occluders: 5000
  extent_vertices: 2000
  places: 20000
  coordinate: 100000.0          # |x|, |y| of anything, metres
  step: 100.0                   # odometry translation per observation, metres

# Relation spatial models (thesis §6.3): the figure's offset from its ground as a Gaussian in
# the ground's frame. frame "view": x along the ray from the robot (at utterance) to the ground,
# y to the robot's left; frame "axis": x along the ground region's principal axis pointing away
# from the robot (falls back to "view" when the ground has no extent).
# nearest: the figure must be the closest node of its label to the ground.
relations:
  behind:       {frame: view, mean: [1.5, 0.0], cov: [[0.25, 0.0], [0.0, 0.16]]}
  in front of:  {frame: view, mean: [-1.5, 0.0], cov: [[0.25, 0.0], [0.0, 0.16]]}
  near:         {frame: view, mean: [0.0, 0.0], cov: [[1.0, 0.0], [0.0, 1.0]]}
  nearest:      {frame: view, mean: [0.0, 0.0], cov: [[1.0, 0.0], [0.0, 1.0]], nearest: true}
  next to:      {frame: view, mean: [0.0, 0.0], cov: [[0.36, 0.0], [0.0, 1.0]]}
  left of:      {frame: view, mean: [0.0, 1.5], cov: [[0.25, 0.0], [0.0, 0.25]]}
  right of:     {frame: view, mean: [0.0, -1.5], cov: [[0.25, 0.0], [0.0, 0.25]]}
  down:         {frame: axis, mean: [6.0, 0.0], cov: [[9.0, 0.0], [0.0, 2.25]]}   # along it, off either side
  after:        {frame: view, mean: [3.0, 0.0], cov: [[2.25, 0.0], [0.0, 1.0]]}
  across from:  {frame: view, mean: [2.5, 0.0], cov: [[0.64, 0.0], [0.0, 2.25]]}
  at the end of: {frame: axis, mean: [8.0, 0.0], cov: [[4.0, 0.0], [0.0, 0.5]]}
  past:         {frame: view, mean: [3.0, 0.0], cov: [[2.25, 0.0], [0.0, 1.0]]}
  through:      {frame: view, mean: [2.5, 0.0], cov: [[1.0, 0.0], [0.0, 1.0]]}
  to:           {frame: view, mean: [0.0, 0.0], cov: [[4.0, 0.0], [0.0, 4.0]]}
  towards:      {frame: view, mean: [0.0, 0.0], cov: [[4.0, 0.0], [0.0, 4.0]]}
default_relation: near          # a relation word with no model of its own
nearest_not_closest: 0.05       # likelihood of "nearest" for a figure that is not the closest of its label
language_prior: true            # false: annotations only set command_id (the "no language" baseline, Table 7.5)

corrections:                    # "not that one" said while the robot heads somewhere (mapper/corrections.py)
  radius: 2.0                   # m: an observed instance this near the place a correction names is rejected,
                                # also when the robot sees it only afterwards
  # the goal a correction leaves open: "not that one" says nothing of where the other one is, so
  # a new one may be anywhere around the robot, not ahead as a command's
  placement:
    object: {mean: [0.0, 0.0], cov: [[25.0, 0.0], [0.0, 25.0]]}
    region: {mean: [0.0, 0.0], cov: [[49.0, 0.0], [0.0, 49.0]]}
