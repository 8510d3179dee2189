# Two rooms joined by a door: the smallest world where a wall hides an object.
name: two-rooms
robot: {x: 1.0, y: 1.0, theta: 0.0}
sensor: {range: 6.0, fov_deg: 120}
walls:
  - [[0.5, 0.5], [9.5, 0.5], [9.5, 4.5], [0.5, 4.5], [0.5, 0.5]]   # outer walls
  - [[5.0, 0.5], [5.0, 1.4]]                                       # partition, door at y 1.4-2.6
  - [[5.0, 2.6], [5.0, 4.5]]
objects:
  - {id: chair1, label: chair, x: 3.0, y: 3.0}
  - {id: hydrant1, label: hydrant, x: 7.5, y: 3.8}
  - {id: table1, label: table, x: 8.0, y: 1.5, footprint: [[7.6, 1.2], [8.4, 1.2], [8.4, 1.8], [7.6, 1.8]]}
regions:
  - {id: west, label: office, polygon: [[0.5, 0.5], [5.0, 0.5], [5.0, 4.5], [0.5, 4.5]]}
  - {id: east, label: kitchen, polygon: [[5.0, 0.5], [9.5, 0.5], [9.5, 4.5], [5.0, 4.5]]}
places: {grid: 1.0}
goal: {object: hydrant1}
command: go to the hydrant in the kitchen
