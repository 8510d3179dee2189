# Cost maps for path constraints and navigation modes (thesis Ch. 8, policy/costmaps).
# Distances in metres.

grid:
  cell: 0.5              # cost-map resolution (thesis Fig. 8.6's grids are about this fine)
  margin: 6.0            # the grid extends this far past everything the robot knows of

features:
  landmark_classes: [building, car, traffic barrel, fire hydrant, gas pump]
  terrains: [grass, asphalt, concrete]
  near_scale: 3.0        # near_<class> = exp(-d / near_scale)
  open_radius: 6.0       # exposure: the free fraction of the square this wide around a cell
  far_from_obstacles: 6.0  # open_far = min(d_obstacle, this) / this
  view_clearance: 8.0    # open_view's watchers stand this clear of anything blocked: squares, not streets or the apron's edge
  obstacle_near: 1.5     # obstacle_near = max(0, 1 - d_obstacle / this)
  side_band: 6.0         # a landmark's sides count this far along the route from it ...
  side_falloff: 3.0      # ... fading over this much more
  side_softness: 1.0     # how sharply left turns into right across the landmark's line

planner:
  min_cost: 0.05         # per metre: every path costs something, so Dijkstra stays valid
  unknown_cost: 0.3      # per metre through space the robot has not seen (optimistic: it may be free)
  step_length: 4.0       # metres of the plan executed before replanning
  edge_radius: 0.55      # a cell is known free this near a known place or an edge between two
  seen_radius: 6.0       # a cell this near a visited place with no place near it is an obstacle
  beside_gap: 2.5        # "to the right of X": this far past X's edge along the side's direction
  arrive: 0.6            # stop when the committed goal's cells are this near ...
  arrive_place: 1.2      # ... or the robot stands on the known place nearest the goal, this near its cells
  goal_radius: 0.5       # a goal in blocked cells is reached at any free cell this near the nearest one
  searches: 3            # hypotheses found empty per decision before moving on anyway
  searched_radius: 2.0   # a hypothesis this near a place searched in vain is dropped
  fit: 4.0               # metres of misfit an observed pair may have and still fit the relation
  solid: [car]            # observed landmarks that block the cells within solid_radius of them
  solid_radius: 1.0
  occluders: [building]  # "the building near the barrel" nobody has seen: the barrel may hide behind its walls
  bodies: [building, car]  # landmarks with a body: "near" them is measured from their walls or footprint ...
  body_radius: 4.5       # ... the blocked region this near their position (half a building's width)
  keep: 0.3             # the last plan's destination costs this fraction less (no dithering)
  particles: 8           # the heaviest distinct (goal, landmark) hypotheses the expected cost sums

learning:                # Maximum Margin Planning (Eq. 8.4, with loss augmentation)
  epochs: 12
  rate: 0.5              # alpha_t = rate / sqrt(t) (at 0.05 the covert term stayed far below the demonstrator's price)
  regularization: 0.001  # lambda
  margin: 1.0            # loss per metre of path farther than `loss_radius` from the demonstration
  loss_radius: 1.0
  heldout: 0.25          # fraction of towns kept out of training for the held-out check
