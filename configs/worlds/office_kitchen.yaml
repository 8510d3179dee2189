name: office-kitchen-s0
command: go to the kitchen that is down the hallway
robot: {x: 2.0, y: -4.0, theta: 1.5707963267948966}
sensor: {range: 5.0, fov_deg: 120.0}
walls:
- - [0.5, -6.5]
  - [16.5, -6.5]
  - [16.5, 6.5]
  - [0.5, 6.5]
  - [0.5, -6.5]
- - [0.5, -1.5]
  - [1.4, -1.5]
- - [2.6, -1.5]
  - [4.5, -1.5]
- - [4.5, -1.5]
  - [4.5, -6.5]
- - [4.5, -1.5]
  - [5.4, -1.5]
- - [6.6, -1.5]
  - [8.5, -1.5]
- - [8.5, -1.5]
  - [8.5, -6.5]
- - [8.5, -1.5]
  - [10.4, -1.5]
- - [11.6, -1.5]
  - [12.5, -1.5]
- - [12.5, -1.5]
  - [12.5, -6.5]
- - [12.5, -1.5]
  - [14.4, -1.5]
- - [15.6, -1.5]
  - [16.5, -1.5]
- - [0.5, 1.5]
  - [4.4, 1.5]
- - [5.6, 1.5]
  - [6.5, 1.5]
- - [6.5, 1.5]
  - [6.5, 6.5]
- - [6.5, 1.5]
  - [9.4, 1.5]
- - [10.6, 1.5]
  - [11.5, 1.5]
- - [11.5, 1.5]
  - [11.5, 6.5]
- - [11.5, 1.5]
  - [13.4, 1.5]
- - [14.6, 1.5]
  - [16.5, 1.5]
objects:
- {id: office-desk, label: desk, x: 1.75, y: -5.75}
- {id: room2-table, label: table, x: 5.75, y: -5.75}
- {id: room3-sink, label: sink, x: 9.75, y: -5.75}
- {id: room4-table, label: table, x: 13.75, y: -5.75}
- {id: room5-sink, label: sink, x: 1.75, y: 5.75}
- {id: room6-elevator, label: elevator, x: 7.75, y: 5.75}
- {id: kitchen-refrigerator, label: refrigerator, x: 12.75, y: 5.75}
- {id: kitchen-microwave, label: microwave, x: 15.25, y: 5.75}
regions:
- id: office
  label: office
  polygon:
  - [0.5, -1.5]
  - [4.5, -1.5]
  - [4.5, -6.5]
  - [0.5, -6.5]
- id: room2
  label: conference room
  polygon:
  - [4.5, -1.5]
  - [8.5, -1.5]
  - [8.5, -6.5]
  - [4.5, -6.5]
- id: room3
  label: bathroom
  polygon:
  - [8.5, -1.5]
  - [12.5, -1.5]
  - [12.5, -6.5]
  - [8.5, -6.5]
- id: room4
  label: lab
  polygon:
  - [12.5, -1.5]
  - [16.5, -1.5]
  - [16.5, -6.5]
  - [12.5, -6.5]
- id: room5
  label: bathroom
  polygon:
  - [0.5, 1.5]
  - [6.5, 1.5]
  - [6.5, 6.5]
  - [0.5, 6.5]
- id: room6
  label: elevator lobby
  polygon:
  - [6.5, 1.5]
  - [11.5, 1.5]
  - [11.5, 6.5]
  - [6.5, 6.5]
- id: kitchen
  label: kitchen
  polygon:
  - [11.5, 1.5]
  - [16.5, 1.5]
  - [16.5, 6.5]
  - [11.5, 6.5]
- id: hallway
  label: hallway
  polygon:
  - [0.5, -1.5]
  - [16.5, -1.5]
  - [16.5, 1.5]
  - [0.5, 1.5]
places: {grid: 1.0}
goal: {region: kitchen, x: 14.0, y: 4.0}
