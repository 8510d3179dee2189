name: office-floor-s1
robot: {x: 26.0, y: 17.0, theta: 0.0}
sensor: {range: 5.0, fov_deg: 120.0}
walls:
- - [-0.5, -0.5]
  - [-0.5, 23.5]
- - [-0.5, -0.5]
  - [34.5, -0.5]
- - [-0.5, 5.5]
  - [1.5, 5.5]
- - [-0.5, 7.5]
  - [4.5, 7.5]
- - [-0.5, 16.5]
  - [6.5, 16.5]
- - [-0.5, 18.5]
  - [4.5, 18.5]
- - [-0.5, 23.5]
  - [34.5, 23.5]
- - [2.5, 5.5]
  - [6.5, 5.5]
- - [5.5, 7.5]
  - [6.5, 7.5]
- - [5.5, 18.5]
  - [6.5, 18.5]
- - [6.5, -0.5]
  - [6.5, 5.5]
- - [6.5, 7.5]
  - [6.5, 16.5]
- - [6.5, 18.5]
  - [6.5, 23.5]
- - [8.5, -0.5]
  - [8.5, 5.5]
- - [8.5, 5.5]
  - [10.5, 5.5]
- - [8.5, 7.5]
  - [8.5, 16.5]
- - [8.5, 7.5]
  - [15.5, 7.5]
- - [8.5, 16.5]
  - [15.5, 16.5]
- - [8.5, 18.5]
  - [8.5, 23.5]
- - [8.5, 18.5]
  - [12.5, 18.5]
- - [11.5, 5.5]
  - [14.5, 5.5]
- - [13.5, -0.5]
  - [13.5, 5.5]
- - [13.5, 18.5]
  - [15.5, 18.5]
- - [15.5, 5.5]
  - [22.5, 5.5]
- - [15.5, 7.5]
  - [15.5, 14.5]
- - [15.5, 15.5]
  - [15.5, 16.5]
- - [15.5, 18.5]
  - [15.5, 23.5]
- - [17.5, 7.5]
  - [17.5, 14.5]
- - [17.5, 7.5]
  - [26.5, 7.5]
- - [17.5, 15.5]
  - [17.5, 16.5]
- - [17.5, 16.5]
  - [26.5, 16.5]
- - [17.5, 18.5]
  - [17.5, 23.5]
- - [17.5, 18.5]
  - [20.5, 18.5]
- - [18.5, -0.5]
  - [18.5, 5.5]
- - [21.5, 18.5]
  - [26.5, 18.5]
- - [23.5, 5.5]
  - [26.5, 5.5]
- - [25.5, -0.5]
  - [25.5, 5.5]
- - [26.5, 7.5]
  - [26.5, 16.5]
- - [26.5, 18.5]
  - [26.5, 23.5]
- - [27.5, 5.5]
  - [30.5, 5.5]
- - [28.5, 7.5]
  - [28.5, 10.5]
- - [28.5, 7.5]
  - [34.5, 7.5]
- - [28.5, 11.5]
  - [28.5, 16.5]
- - [28.5, 16.5]
  - [34.5, 16.5]
- - [28.5, 18.5]
  - [28.5, 21.5]
- - [28.5, 18.5]
  - [34.5, 18.5]
- - [28.5, 22.5]
  - [28.5, 23.5]
- - [29.5, -0.5]
  - [29.5, 5.5]
- - [31.5, 5.5]
  - [34.5, 5.5]
- - [34.5, -0.5]
  - [34.5, 23.5]
objects:
- {id: door1, label: door, x: 2.0, y: 5.5}
- {id: door2, label: door, x: 11.0, y: 5.5}
- {id: door3, label: door, x: 15.0, y: 5.5}
- {id: door4, label: door, x: 23.0, y: 5.5}
- {id: door5, label: door, x: 27.0, y: 5.5}
- {id: door6, label: door, x: 31.0, y: 5.5}
- {id: door7, label: door, x: 5.0, y: 7.5}
- {id: door8, label: door, x: 15.5, y: 15.0}
- {id: door9, label: door, x: 17.5, y: 15.0}
- {id: door10, label: door, x: 28.5, y: 11.0}
- {id: door11, label: door, x: 5.0, y: 18.5}
- {id: door12, label: door, x: 13.0, y: 18.5}
- {id: door13, label: door, x: 21.0, y: 18.5}
- {id: door14, label: door, x: 28.5, y: 22.0}
- {id: intersection1, label: intersection, x: 7.5, y: 6.5}
- {id: intersection2, label: intersection, x: 7.5, y: 6.5}
- {id: intersection3, label: intersection, x: 7.5, y: 17.5}
- {id: intersection4, label: intersection, x: 7.5, y: 17.5}
- {id: intersection5, label: intersection, x: 16.5, y: 6.5}
- {id: intersection6, label: intersection, x: 16.5, y: 17.5}
- {id: intersection7, label: intersection, x: 16.5, y: 17.5}
- {id: intersection8, label: intersection, x: 27.5, y: 6.5}
- {id: intersection9, label: intersection, x: 27.5, y: 17.5}
- {id: intersection10, label: intersection, x: 27.5, y: 17.5}
- {id: water_fountain1, label: water fountain, x: 1.0, y: 16.7}
- {id: water_fountain2, label: water fountain, x: 15.7, y: 9.0}
- {id: trash_can1, label: trash can, x: 24.0, y: 7.3}
- {id: whiteboard1, label: whiteboard, x: 25.0, y: 18.3}
- {id: whiteboard2, label: whiteboard, x: 6.7, y: 15.0}
- {id: mailbox1, label: mailbox, x: 26.0, y: 18.3}
- {id: phone1, label: phone, x: 22.0, y: 5.7}
- {id: cabinet1, label: cabinet, x: 14.0, y: 5.7}
- {id: elevator1, label: elevator, x: 26.0, y: 16.7}
- {id: elevator2, label: elevator, x: 14.0, y: 16.7}
- {id: stairs1, label: stairs, x: 27.0, y: 23.3}
- {id: window1, label: window, x: 29.0, y: 23.3}
- {id: window2, label: window, x: 22.0, y: -0.3}
- {id: desk1, label: desk, x: 2.933, y: 4.929}
- {id: cabinet2, label: cabinet, x: 2.901, y: 3.215}
- {id: refrigerator1, label: refrigerator, x: 10.935, y: 1.944}
- {id: microwave1, label: microwave, x: 9.801, y: 1.953}
- {id: table1, label: table, x: 11.985, y: -0.064}
- {id: desk2, label: desk, x: 16.135, y: 1.828}
- {id: cabinet3, label: cabinet, x: 18.039, y: 1.868}
- {id: desk3, label: desk, x: 25.029, y: 4.754}
- {id: cabinet4, label: cabinet, x: 20.124, y: 1.225}
- {id: couch1, label: couch, x: 26.011, y: 5.063}
- {id: couch2, label: couch, x: 26.792, y: 2.774}
- {id: table2, label: table, x: 29.218, y: 3.94}
- {id: desk4, label: desk, x: 31.898, y: 4.911}
- {id: cabinet5, label: cabinet, x: 30.876, y: 3.165}
- {id: desk5, label: desk, x: 0.938, y: 12.053}
- {id: cabinet6, label: cabinet, x: 1.098, y: 10.199}
- {id: desk6, label: desk, x: 9.898, y: 16.126}
- {id: cabinet7, label: cabinet, x: 10.075, y: 12.1}
- {id: desk7, label: desk, x: 25.916, y: 12.055}
- {id: cabinet8, label: cabinet, x: 22.09, y: 15.784}
- {id: table3, label: table, x: 32.047, y: 13.81}
- {id: whiteboard3, label: whiteboard, x: 29.025, y: 9.041}
- {id: desk8, label: desk, x: 2.814, y: 19.814}
- {id: cabinet9, label: cabinet, x: 3.954, y: 19.803}
- {id: desk9, label: desk, x: 14.194, y: 20.825}
- {id: cabinet10, label: cabinet, x: 12.125, y: 20.814}
- {id: table4, label: table, x: 32.853, y: 22.996}
- {id: whiteboard4, label: whiteboard, x: 29.136, y: 20.136}
regions:
- id: room1
  label: office
  polygon:
  - [-0.5, -0.5]
  - [6.5, -0.5]
  - [6.5, 5.5]
  - [-0.5, 5.5]
- id: room2
  label: kitchen
  polygon:
  - [8.5, -0.5]
  - [13.5, -0.5]
  - [13.5, 5.5]
  - [8.5, 5.5]
- id: room3
  label: office
  polygon:
  - [13.5, -0.5]
  - [18.5, -0.5]
  - [18.5, 5.5]
  - [13.5, 5.5]
- id: room4
  label: office
  polygon:
  - [18.5, -0.5]
  - [25.5, -0.5]
  - [25.5, 5.5]
  - [18.5, 5.5]
- id: room5
  label: lounge
  polygon:
  - [25.5, -0.5]
  - [29.5, -0.5]
  - [29.5, 5.5]
  - [25.5, 5.5]
- id: room6
  label: office
  polygon:
  - [29.5, -0.5]
  - [34.5, -0.5]
  - [34.5, 5.5]
  - [29.5, 5.5]
- id: room7
  label: office
  polygon:
  - [-0.5, 7.5]
  - [6.5, 7.5]
  - [6.5, 16.5]
  - [-0.5, 16.5]
- id: room8
  label: office
  polygon:
  - [8.5, 7.5]
  - [15.5, 7.5]
  - [15.5, 16.5]
  - [8.5, 16.5]
- id: room9
  label: office
  polygon:
  - [17.5, 7.5]
  - [26.5, 7.5]
  - [26.5, 16.5]
  - [17.5, 16.5]
- id: room10
  label: conference room
  polygon:
  - [28.5, 7.5]
  - [34.5, 7.5]
  - [34.5, 16.5]
  - [28.5, 16.5]
- id: room11
  label: office
  polygon:
  - [-0.5, 18.5]
  - [6.5, 18.5]
  - [6.5, 23.5]
  - [-0.5, 23.5]
- id: room12
  label: office
  polygon:
  - [8.5, 18.5]
  - [15.5, 18.5]
  - [15.5, 23.5]
  - [8.5, 23.5]
- id: room13
  label: bathroom
  polygon:
  - [17.5, 18.5]
  - [26.5, 18.5]
  - [26.5, 23.5]
  - [17.5, 23.5]
- id: room14
  label: conference room
  polygon:
  - [28.5, 18.5]
  - [34.5, 18.5]
  - [34.5, 23.5]
  - [28.5, 23.5]
- id: hall1
  label: hallway
  polygon:
  - [-0.5, 5.5]
  - [34.5, 5.5]
  - [34.5, 7.5]
  - [-0.5, 7.5]
- id: hall2
  label: hallway
  polygon:
  - [-0.5, 16.5]
  - [34.5, 16.5]
  - [34.5, 18.5]
  - [-0.5, 18.5]
- id: hall3
  label: hallway
  polygon:
  - [6.5, -0.5]
  - [8.5, -0.5]
  - [8.5, 5.5]
  - [6.5, 5.5]
- id: hall4
  label: hallway
  polygon:
  - [6.5, 7.5]
  - [8.5, 7.5]
  - [8.5, 16.5]
  - [6.5, 16.5]
- id: hall5
  label: hallway
  polygon:
  - [6.5, 18.5]
  - [8.5, 18.5]
  - [8.5, 23.5]
  - [6.5, 23.5]
- id: hall6
  label: hallway
  polygon:
  - [15.5, 7.5]
  - [17.5, 7.5]
  - [17.5, 16.5]
  - [15.5, 16.5]
- id: hall7
  label: hallway
  polygon:
  - [15.5, 18.5]
  - [17.5, 18.5]
  - [17.5, 23.5]
  - [15.5, 23.5]
- id: hall8
  label: hallway
  polygon:
  - [26.5, 7.5]
  - [28.5, 7.5]
  - [28.5, 16.5]
  - [26.5, 16.5]
- id: hall9
  label: hallway
  polygon:
  - [26.5, 18.5]
  - [28.5, 18.5]
  - [28.5, 23.5]
  - [26.5, 23.5]
places: {grid: 1.0}
