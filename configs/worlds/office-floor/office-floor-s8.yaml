name: office-floor-s8
robot: {x: 12.0, y: 10.0, theta: 3.141593}
sensor: {range: 5.0, fov_deg: 120.0}
walls:
- - [-0.5, -0.5]
  - [-0.5, 21.5]
- - [-0.5, -0.5]
  - [36.5, -0.5]
- - [-0.5, 8.5]
  - [0.5, 8.5]
- - [-0.5, 10.5]
  - [1.5, 10.5]
- - [-0.5, 21.5]
  - [36.5, 21.5]
- - [1.5, 8.5]
  - [5.5, 8.5]
- - [2.5, 10.5]
  - [8.5, 10.5]
- - [3.5, -0.5]
  - [3.5, 8.5]
- - [4.5, 10.5]
  - [4.5, 21.5]
- - [6.5, 8.5]
  - [8.5, 8.5]
- - [8.5, -0.5]
  - [8.5, 8.5]
- - [8.5, 10.5]
  - [8.5, 15.5]
- - [8.5, 16.5]
  - [8.5, 21.5]
- - [10.5, -0.5]
  - [10.5, 5.5]
- - [10.5, 6.5]
  - [10.5, 8.5]
- - [10.5, 8.5]
  - [19.5, 8.5]
- - [10.5, 10.5]
  - [10.5, 21.5]
- - [10.5, 10.5]
  - [11.5, 10.5]
- - [12.5, 10.5]
  - [19.5, 10.5]
- - [15.5, 10.5]
  - [15.5, 21.5]
- - [19.5, -0.5]
  - [19.5, 8.5]
- - [19.5, 10.5]
  - [19.5, 19.5]
- - [19.5, 20.5]
  - [19.5, 21.5]
- - [21.5, -0.5]
  - [21.5, 8.5]
- - [21.5, 8.5]
  - [27.5, 8.5]
- - [21.5, 10.5]
  - [21.5, 21.5]
- - [21.5, 10.5]
  - [25.5, 10.5]
- - [26.5, 10.5]
  - [27.5, 10.5]
- - [27.5, -0.5]
  - [27.5, 1.5]
- - [27.5, 2.5]
  - [27.5, 8.5]
- - [27.5, 10.5]
  - [27.5, 21.5]
- - [29.5, -0.5]
  - [29.5, 8.5]
- - [29.5, 8.5]
  - [33.5, 8.5]
- - [29.5, 10.5]
  - [29.5, 11.5]
- - [29.5, 10.5]
  - [36.5, 10.5]
- - [29.5, 12.5]
  - [29.5, 21.5]
- - [34.5, 8.5]
  - [36.5, 8.5]
- - [36.5, -0.5]
  - [36.5, 21.5]
objects:
- {id: door1, label: door, x: 1.0, y: 8.5}
- {id: door2, label: door, x: 6.0, y: 8.5}
- {id: door3, label: door, x: 10.5, y: 6.0}
- {id: door4, label: door, x: 27.5, y: 2.0}
- {id: door5, label: door, x: 34.0, y: 8.5}
- {id: door6, label: door, x: 2.0, y: 10.5}
- {id: door7, label: door, x: 8.5, y: 16.0}
- {id: door8, label: door, x: 12.0, y: 10.5}
- {id: door9, label: door, x: 19.5, y: 20.0}
- {id: door10, label: door, x: 26.0, y: 10.5}
- {id: door11, label: door, x: 29.5, y: 12.0}
- {id: intersection1, label: intersection, x: 9.5, y: 9.5}
- {id: intersection2, label: intersection, x: 9.5, y: 9.5}
- {id: intersection3, label: intersection, x: 20.5, y: 9.5}
- {id: intersection4, label: intersection, x: 20.5, y: 9.5}
- {id: intersection5, label: intersection, x: 28.5, y: 9.5}
- {id: intersection6, label: intersection, x: 28.5, y: 9.5}
- {id: water_fountain1, label: water fountain, x: 29.3, y: 18.0}
- {id: trash_can1, label: trash can, x: 19.7, y: 4.0}
- {id: whiteboard1, label: whiteboard, x: 19.7, y: 1.0}
- {id: whiteboard2, label: whiteboard, x: 8.7, y: 11.0}
- {id: tank1, label: tank, x: 21.3, y: 17.0}
- {id: phone1, label: phone, x: 21.3, y: 1.0}
- {id: cabinet1, label: cabinet, x: 29.3, y: 21.0}
- {id: elevator1, label: elevator, x: 21.3, y: 2.0}
- {id: stairs1, label: stairs, x: 10.3, y: 8.0}
- {id: window1, label: window, x: 13.0, y: -0.3}
- {id: window2, label: window, x: -0.3, y: 17.0}
- {id: window3, label: window, x: 24.0, y: 21.3}
- {id: window4, label: window, x: 14.0, y: -0.3}
- {id: copier1, label: copier, x: -0.138, y: 0.059}
- {id: printer1, label: printer, x: 3.238, y: 0.032}
- {id: refrigerator1, label: refrigerator, x: 7.091, y: 7.964}
- {id: microwave1, label: microwave, x: 6.01, y: 3.935}
- {id: table1, label: table, x: 5.908, y: 6.08}
- {id: desk1, label: desk, x: 13.216, y: 1.244}
- {id: cabinet2, label: cabinet, x: 17.892, y: 6.828}
- {id: couch1, label: couch, x: 36.03, y: 3.895}
- {id: couch2, label: couch, x: 31.832, y: -0.216}
- {id: table2, label: table, x: 31.992, y: 5.816}
- {id: table3, label: table, x: 2.197, y: 12.853}
- {id: whiteboard3, label: whiteboard, x: 3.1, y: 17.238}
- {id: desk2, label: desk, x: 5.853, y: 15.98}
- {id: cabinet3, label: cabinet, x: 7.003, y: 13.757}
- {id: desk3, label: desk, x: 11.952, y: 20.034}
- {id: cabinet4, label: cabinet, x: 11.218, y: 15.088}
- {id: desk4, label: desk, x: 16.871, y: 18.206}
- {id: cabinet5, label: cabinet, x: 17.95, y: 15.102}
- {id: desk5, label: desk, x: 32.243, y: 21.023}
- {id: cabinet6, label: cabinet, x: 31.925, y: 18.799}
regions:
- id: room1
  label: copy room
  polygon:
  - [-0.5, -0.5]
  - [3.5, -0.5]
  - [3.5, 8.5]
  - [-0.5, 8.5]
- id: room2
  label: kitchen
  polygon:
  - [3.5, -0.5]
  - [8.5, -0.5]
  - [8.5, 8.5]
  - [3.5, 8.5]
- id: room3
  label: office
  polygon:
  - [10.5, -0.5]
  - [19.5, -0.5]
  - [19.5, 8.5]
  - [10.5, 8.5]
- id: room4
  label: bathroom
  polygon:
  - [21.5, -0.5]
  - [27.5, -0.5]
  - [27.5, 8.5]
  - [21.5, 8.5]
- id: room5
  label: lounge
  polygon:
  - [29.5, -0.5]
  - [36.5, -0.5]
  - [36.5, 8.5]
  - [29.5, 8.5]
- id: room6
  label: conference room
  polygon:
  - [-0.5, 10.5]
  - [4.5, 10.5]
  - [4.5, 21.5]
  - [-0.5, 21.5]
- id: room7
  label: office
  polygon:
  - [4.5, 10.5]
  - [8.5, 10.5]
  - [8.5, 21.5]
  - [4.5, 21.5]
- id: room8
  label: office
  polygon:
  - [10.5, 10.5]
  - [15.5, 10.5]
  - [15.5, 21.5]
  - [10.5, 21.5]
- id: room9
  label: office
  polygon:
  - [15.5, 10.5]
  - [19.5, 10.5]
  - [19.5, 21.5]
  - [15.5, 21.5]
- id: room10
  label: bathroom
  polygon:
  - [21.5, 10.5]
  - [27.5, 10.5]
  - [27.5, 21.5]
  - [21.5, 21.5]
- id: room11
  label: office
  polygon:
  - [29.5, 10.5]
  - [36.5, 10.5]
  - [36.5, 21.5]
  - [29.5, 21.5]
- id: hall1
  label: hallway
  polygon:
  - [-0.5, 8.5]
  - [36.5, 8.5]
  - [36.5, 10.5]
  - [-0.5, 10.5]
- id: hall2
  label: hallway
  polygon:
  - [8.5, -0.5]
  - [10.5, -0.5]
  - [10.5, 8.5]
  - [8.5, 8.5]
- id: hall3
  label: hallway
  polygon:
  - [8.5, 10.5]
  - [10.5, 10.5]
  - [10.5, 21.5]
  - [8.5, 21.5]
- id: hall4
  label: hallway
  polygon:
  - [19.5, -0.5]
  - [21.5, -0.5]
  - [21.5, 8.5]
  - [19.5, 8.5]
- id: hall5
  label: hallway
  polygon:
  - [19.5, 10.5]
  - [21.5, 10.5]
  - [21.5, 21.5]
  - [19.5, 21.5]
- id: hall6
  label: hallway
  polygon:
  - [27.5, -0.5]
  - [29.5, -0.5]
  - [29.5, 8.5]
  - [27.5, 8.5]
- id: hall7
  label: hallway
  polygon:
  - [27.5, 10.5]
  - [29.5, 10.5]
  - [29.5, 21.5]
  - [27.5, 21.5]
places: {grid: 1.0}
