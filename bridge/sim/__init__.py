"""The simulated robot: world files, a sensor that obeys range and line of sight, the
robot-sim peer, world generators and pictures (thesis §4.5.1, §6.3, §7.3-7.4)."""
