# A hall and two rooms east of it, a cone in each; the hydrant is in the north room, out of
# sight of the south one: "go to the cone, then go to the hydrant" stopped at the south cone
# can only find the hydrant by going back to the other cone (policy/across.py, thesis §9.3).
name: two-cones
robot: {x: 1.0, y: 5.0, theta: 0.0}
sensor: {range: 6.0, fov_deg: 120}
walls:
  - [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0], [0.0, 0.0]]   # outer walls
  - [[4.0, 5.0], [10.0, 5.0]]                                          # between the north and south rooms
objects:
  - {id: cone1, label: cone, x: 5.0, y: 7.0}
  - {id: cone2, label: cone, x: 5.0, y: 3.0}
  - {id: hydrant1, label: hydrant, x: 8.5, y: 8.5}
places: {grid: 1.0}
goal: {object: hydrant1}
command: go to the cone, then go to the hydrant
