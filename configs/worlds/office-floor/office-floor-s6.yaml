name: office-floor-s6
robot: {x: 15.0, y: 9.0, theta: -1.570796}
sensor: {range: 5.0, fov_deg: 120.0}
walls:
- - [-0.5, -0.5]
  - [-0.5, 23.5]
- - [-0.5, -0.5]
  - [33.5, -0.5]
- - [-0.5, 5.5]
  - [4.5, 5.5]
- - [-0.5, 7.5]
  - [0.5, 7.5]
- - [-0.5, 14.5]
  - [13.5, 14.5]
- - [-0.5, 16.5]
  - [3.5, 16.5]
- - [-0.5, 23.5]
  - [33.5, 23.5]
- - [1.5, 7.5]
  - [5.5, 7.5]
- - [3.5, 7.5]
  - [3.5, 14.5]
- - [4.5, 16.5]
  - [8.5, 16.5]
- - [5.5, 5.5]
  - [13.5, 5.5]
- - [6.5, -0.5]
  - [6.5, 5.5]
- - [6.5, 7.5]
  - [13.5, 7.5]
- - [6.5, 16.5]
  - [6.5, 23.5]
- - [7.5, 7.5]
  - [7.5, 14.5]
- - [9.5, 16.5]
  - [13.5, 16.5]
- - [13.5, -0.5]
  - [13.5, 3.5]
- - [13.5, 4.5]
  - [13.5, 5.5]
- - [13.5, 7.5]
  - [13.5, 11.5]
- - [13.5, 12.5]
  - [13.5, 14.5]
- - [13.5, 16.5]
  - [13.5, 23.5]
- - [15.5, -0.5]
  - [15.5, 5.5]
- - [15.5, 5.5]
  - [23.5, 5.5]
- - [15.5, 7.5]
  - [15.5, 14.5]
- - [15.5, 7.5]
  - [23.5, 7.5]
- - [15.5, 14.5]
  - [20.5, 14.5]
- - [15.5, 16.5]
  - [15.5, 19.5]
- - [15.5, 16.5]
  - [22.5, 16.5]
- - [15.5, 20.5]
  - [15.5, 23.5]
- - [21.5, 14.5]
  - [23.5, 14.5]
- - [21.5, 16.5]
  - [21.5, 23.5]
- - [23.5, -0.5]
  - [23.5, 2.5]
- - [23.5, 3.5]
  - [23.5, 5.5]
- - [23.5, 7.5]
  - [23.5, 14.5]
- - [23.5, 16.5]
  - [29.5, 16.5]
- - [25.5, -0.5]
  - [25.5, 1.5]
- - [25.5, 2.5]
  - [25.5, 5.5]
- - [25.5, 5.5]
  - [33.5, 5.5]
- - [25.5, 7.5]
  - [25.5, 14.5]
- - [25.5, 7.5]
  - [31.5, 7.5]
- - [25.5, 14.5]
  - [33.5, 14.5]
- - [26.5, 16.5]
  - [26.5, 23.5]
- - [30.5, 16.5]
  - [33.5, 16.5]
- - [32.5, 7.5]
  - [33.5, 7.5]
- - [33.5, -0.5]
  - [33.5, 23.5]
objects:
- {id: door1, label: door, x: 5.0, y: 5.5}
- {id: door2, label: door, x: 13.5, y: 4.0}
- {id: door3, label: door, x: 23.5, y: 3.0}
- {id: door4, label: door, x: 25.5, y: 2.0}
- {id: door5, label: door, x: 1.0, y: 7.5}
- {id: door6, label: door, x: 6.0, y: 7.5}
- {id: door7, label: door, x: 13.5, y: 12.0}
- {id: door8, label: door, x: 21.0, y: 14.5}
- {id: door9, label: door, x: 32.0, y: 7.5}
- {id: door10, label: door, x: 4.0, y: 16.5}
- {id: door11, label: door, x: 9.0, y: 16.5}
- {id: door12, label: door, x: 15.5, y: 20.0}
- {id: door13, label: door, x: 23.0, y: 16.5}
- {id: door14, label: door, x: 30.0, y: 16.5}
- {id: intersection1, label: intersection, x: 14.5, y: 6.5}
- {id: intersection2, label: intersection, x: 14.5, y: 6.5}
- {id: intersection3, label: intersection, x: 14.5, y: 15.5}
- {id: intersection4, label: intersection, x: 14.5, y: 15.5}
- {id: intersection5, label: intersection, x: 24.5, y: 6.5}
- {id: intersection6, label: intersection, x: 24.5, y: 6.5}
- {id: intersection7, label: intersection, x: 24.5, y: 15.5}
- {id: water_fountain1, label: water fountain, x: 7.0, y: 7.3}
- {id: water_fountain2, label: water fountain, x: 22.0, y: 5.7}
- {id: trash_can1, label: trash can, x: 7.0, y: 5.7}
- {id: trash_can2, label: trash can, x: 13.0, y: 7.3}
- {id: whiteboard1, label: whiteboard, x: 22.0, y: 16.3}
- {id: whiteboard2, label: whiteboard, x: 15.3, y: 5.0}
- {id: mailbox1, label: mailbox, x: 13.7, y: 13.0}
- {id: phone1, label: phone, x: 15.3, y: 18.0}
- {id: cabinet1, label: cabinet, x: 13.7, y: 1.0}
- {id: elevator1, label: elevator, x: 2.0, y: 5.7}
- {id: elevator2, label: elevator, x: 15.3, y: 22.0}
- {id: stairs1, label: stairs, x: 22.0, y: 7.3}
- {id: couch1, label: couch, x: 26.0, y: 5.7}
- {id: window1, label: window, x: 33.3, y: 4.0}
- {id: window2, label: window, x: 33.3, y: 6.0}
- {id: window3, label: window, x: -0.3, y: 2.0}
- {id: table1, label: table, x: 0.196, y: 1.13}
- {id: cabinet2, label: cabinet, x: 6.092, y: 3.173}
- {id: whiteboard3, label: whiteboard, x: 1.974, y: 0.966}
- {id: desk1, label: desk, x: 10.792, y: 4.832}
- {id: cabinet3, label: cabinet, x: 9.191, y: 0.245}
- {id: desk2, label: desk, x: 16.922, y: 2.067}
- {id: cabinet4, label: cabinet, x: 23.192, y: 0.822}
- {id: table2, label: table, x: 30.856, y: 2.778}
- {id: cabinet5, label: cabinet, x: 32.178, y: 3.877}
- {id: whiteboard4, label: whiteboard, x: 27.021, y: 3.171}
- {id: desk3, label: desk, x: 0.166, y: 10.99}
- {id: cabinet6, label: cabinet, x: 1.902, y: 9.233}
- {id: desk4, label: desk, x: 5.19, y: 8.158}
- {id: cabinet7, label: cabinet, x: 4.877, y: 14.191}
- {id: couch2, label: couch, x: 7.905, y: 10.023}
- {id: couch3, label: couch, x: 12.125, y: 8.983}
- {id: table3, label: table, x: 11.139, y: 11.761}
- {id: desk5, label: desk, x: 19.193, y: 8.218}
- {id: cabinet8, label: cabinet, x: 23.127, y: 8.976}
- {id: desk6, label: desk, x: 30.117, y: 12.945}
- {id: cabinet9, label: cabinet, x: 28.891, y: 12.076}
- {id: refrigerator1, label: refrigerator, x: 5.785, y: 16.947}
- {id: microwave1, label: microwave, x: 6.014, y: 20.791}
- {id: table4, label: table, x: 1.187, y: 19.206}
- {id: desk7, label: desk, x: 9.798, y: 20.978}
- {id: cabinet10, label: cabinet, x: 11.935, y: 20.932}
- {id: table5, label: table, x: 18.066, y: 21.809}
- {id: whiteboard5, label: whiteboard, x: 18.826, y: 20.187}
- {id: desk8, label: desk, x: 33.016, y: 18.78}
- {id: cabinet11, label: cabinet, x: 29.11, y: 21.813}
regions:
- id: room1
  label: lab
  polygon:
  - [-0.5, -0.5]
  - [6.5, -0.5]
  - [6.5, 5.5]
  - [-0.5, 5.5]
- id: room2
  label: office
  polygon:
  - [6.5, -0.5]
  - [13.5, -0.5]
  - [13.5, 5.5]
  - [6.5, 5.5]
- id: room3
  label: office
  polygon:
  - [15.5, -0.5]
  - [23.5, -0.5]
  - [23.5, 5.5]
  - [15.5, 5.5]
- id: room4
  label: lab
  polygon:
  - [25.5, -0.5]
  - [33.5, -0.5]
  - [33.5, 5.5]
  - [25.5, 5.5]
- id: room5
  label: office
  polygon:
  - [-0.5, 7.5]
  - [3.5, 7.5]
  - [3.5, 14.5]
  - [-0.5, 14.5]
- id: room6
  label: office
  polygon:
  - [3.5, 7.5]
  - [7.5, 7.5]
  - [7.5, 14.5]
  - [3.5, 14.5]
- id: room7
  label: lounge
  polygon:
  - [7.5, 7.5]
  - [13.5, 7.5]
  - [13.5, 14.5]
  - [7.5, 14.5]
- id: room8
  label: office
  polygon:
  - [15.5, 7.5]
  - [23.5, 7.5]
  - [23.5, 14.5]
  - [15.5, 14.5]
- id: room9
  label: office
  polygon:
  - [25.5, 7.5]
  - [33.5, 7.5]
  - [33.5, 14.5]
  - [25.5, 14.5]
- id: room10
  label: kitchen
  polygon:
  - [-0.5, 16.5]
  - [6.5, 16.5]
  - [6.5, 23.5]
  - [-0.5, 23.5]
- id: room11
  label: office
  polygon:
  - [6.5, 16.5]
  - [13.5, 16.5]
  - [13.5, 23.5]
  - [6.5, 23.5]
- id: room12
  label: conference room
  polygon:
  - [15.5, 16.5]
  - [21.5, 16.5]
  - [21.5, 23.5]
  - [15.5, 23.5]
- id: room13
  label: bathroom
  polygon:
  - [21.5, 16.5]
  - [26.5, 16.5]
  - [26.5, 23.5]
  - [21.5, 23.5]
- id: room14
  label: office
  polygon:
  - [26.5, 16.5]
  - [33.5, 16.5]
  - [33.5, 23.5]
  - [26.5, 23.5]
- id: hall1
  label: hallway
  polygon:
  - [-0.5, 5.5]
  - [33.5, 5.5]
  - [33.5, 7.5]
  - [-0.5, 7.5]
- id: hall2
  label: hallway
  polygon:
  - [-0.5, 14.5]
  - [33.5, 14.5]
  - [33.5, 16.5]
  - [-0.5, 16.5]
- id: hall3
  label: hallway
  polygon:
  - [13.5, -0.5]
  - [15.5, -0.5]
  - [15.5, 5.5]
  - [13.5, 5.5]
- id: hall4
  label: hallway
  polygon:
  - [13.5, 7.5]
  - [15.5, 7.5]
  - [15.5, 14.5]
  - [13.5, 14.5]
- id: hall5
  label: hallway
  polygon:
  - [13.5, 16.5]
  - [15.5, 16.5]
  - [15.5, 23.5]
  - [13.5, 23.5]
- id: hall6
  label: hallway
  polygon:
  - [23.5, -0.5]
  - [25.5, -0.5]
  - [25.5, 5.5]
  - [23.5, 5.5]
- id: hall7
  label: hallway
  polygon:
  - [23.5, 7.5]
  - [25.5, 7.5]
  - [25.5, 14.5]
  - [23.5, 14.5]
places: {grid: 1.0}
