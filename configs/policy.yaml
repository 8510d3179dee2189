# Belief-space policy and imitation learning (thesis Ch. 3, 4, 6). Loaded by policy/settings.py.
features:
  length_scale: 10.0      # m; distances enter the features divided by this (§3.4)
  near_radius: 1.5        # m; "ends near the landmark" and the exp(-d / near_radius) closeness
  pass_radius: 3.0        # m; lateral distance within which a path "passes" a landmark
  through_radius: 1.0     # m; lateral distance within which a path "goes through" a landmark
  moments: 2              # K of Eq. 6.3-6.5 (mean and variance)
  count_radius: 2.0       # m; lateral distance within which a path passes an instance it counts ("the second door")
  ordinal_reach: 10.0     # m; how far ahead of a path's end another instance makes it not "the last"
  constraint_match: 0.7   # language.relatedness from which a label is a path constraint's landmark
  facing_verbs: [face]    # verbs whose stop ends facing the grounded landmark ("face the easel")
learning:
  iterations: 15          # N DAgger iterations (§6.3 used 15)
  gamma: 0.5              # learning rate alpha_t = t^-gamma (Eq. 4.9; §6.3 used 0.7, too fast a decay for
                          # our ~10^4-example aggregates: training hinge 0.81 vs 0.93, held-out expert match 60% vs 52%)
  regularization: 1.0e-4  # lambda of Eq. 6.13
  passes: 3               # subgradient sweeps over the aggregated data per DAgger iteration
  max_actions_per_state: 1024   # actions of a visited state its own iteration trains on (office floors: ~680)
  max_actions_per_example: 48   # kept after it: expert, stops, the cheapest under the trained weights, a random rest
  margin_radius: 0.0      # m: the hinge margin of an action grows with how far from the expert's it leaves
                          # the robot, 1 from this far (0: the thesis' uniform margin, Eq. 6.12)
  landmark_margin: 1.0    # the margin of an action grounding another landmark than the expert's
  seed: 0
  rollout_particles: 10   # map particles in DAgger's rollouts (the mapper's own default, 50, in eval and follow):
                          # the same mapper code at half the cost per rollout (0.41 vs 0.81 CPU s for 14 office-floor
                          # expert rollouts); the learned weights only need the moments of the particles' features
episode:
  max_steps: 40           # decisions before a run gives up
  training_max_steps: 12  # decisions per SDC during DAgger data collection
peer:
  map_timeout: 5.0        # s without a matching distribution before a "waiting" status
  give_up_after: 60.0     # s of one wait (for a map, a move, an observation) before the command is given up
  top_alternatives: 3     # alternatives (with costs) in each decision status
confirmation:             # one more look before stopping at a landmark the map is not sure exists (policy/confirmation.py)
  existence: 0.98         # particle mass from which an observed landmark near the robot counts as there
  least: 0.5              # ... below which, when the looks have not settled it, the robot has not arrived there
  max_looks: 3            # looks from one place per clause before it stops, or moves on if below `least`
  same_object_m: 1.0      # m; observed nodes of different particles this close are one object
  look_within_m: 3.0      # m; an uncertain landmark this near a stop (or within near_radius) is looked at first
questions:                # asking when the words do not decide what a clause's landmark is (policy/questions.py)
  ask: false              # the policy peer asks only when told to (`langmap policy --ask`): nobody may be there to answer
  price_m: 0.1            # m of travel a question is worth to the person asked: ask only when the answer saves more
  max_share: 0.95         # ask only when no alternative holds more of the particle mass than this
  min_share: 0.1          # an alternative with less mass is not offered
  same_object_m: 1.0      # m; observed nodes of different particles this close are one object
  label_match: 0.7        # language.relatedness from which a node's label is the clause's landmark
  near_m: 3.0             # m; a landmark this near an option describes it ("the one near the cone")
  answer_match: 0.5       # share of an answer's telling words an option must hold to be the one picked
  wait_s: 20.0            # s the policy peer waits for an answer before carrying on with its best guess
across:                   # going back across clauses when a later one cannot be grounded from the earlier stop (policy/across.py)
  reopen: true            # false: a stop that ends a clause is final (the thesis' policy)
  min_decisions: 2        # decisions of the later clause before the earlier stop may be reopened
  reach_m: 5.0            # m; the later clause's landmark counts as found from the stop within this distance
  max_reach_mass: 0.2     # reopen when the particle mass of maps with it within reach is below this
  min_share: 0.25         # ... and the earlier clause's landmark has another observed alternative with this much mass
  ended_at_m: 2.0         # m; the earlier clause's alternatives this near where it stopped are the one it stopped at
  same_object_m: 1.0      # m; observed nodes of different particles this close are one object
  label_match: 0.7        # language.relatedness from which a node's label is the clause's landmark
