name: hydrant-cone-2H1C-behind-r3-s3
command: go to the hydrant behind the cone
robot: {x: 0.5, y: 0.0, theta: 0.0}
sensor: {range: 3.0, fov_deg: 120.0}
walls:
- - [0.0, -6.0]
  - [12.0, -6.0]
  - [12.0, 6.0]
  - [0.0, 6.0]
  - [0.0, -6.0]
objects:
- {id: hydrant1, label: hydrant, x: 10.755, y: 0.552}
- {id: hydrant2, label: hydrant, x: 5.782, y: -3.539}
- {id: cone1, label: cone, x: 9.133, y: 0.854}
regions:
- id: room
  label: room
  polygon:
  - [0.0, -6.0]
  - [12.0, -6.0]
  - [12.0, 6.0]
  - [0.0, 6.0]
places: {grid: 1.0}
goal: {object: hydrant1, x: 10.755, y: 0.552}
