name: office-floor-s0
robot: {x: 10.0, y: 14.0, theta: 0.0}
sensor: {range: 5.0, fov_deg: 120.0}
walls:
- - [-0.5, -0.5]
  - [-0.5, 24.5]
- - [-0.5, -0.5]
  - [38.5, -0.5]
- - [-0.5, 4.5]
  - [0.5, 4.5]
- - [-0.5, 6.5]
  - [1.5, 6.5]
- - [-0.5, 12.5]
  - [13.5, 12.5]
- - [-0.5, 14.5]
  - [2.5, 14.5]
- - [-0.5, 24.5]
  - [38.5, 24.5]
- - [1.5, 4.5]
  - [13.5, 4.5]
- - [2.5, 6.5]
  - [5.5, 6.5]
- - [3.5, 14.5]
  - [7.5, 14.5]
- - [4.5, 6.5]
  - [4.5, 12.5]
- - [4.5, 14.5]
  - [4.5, 24.5]
- - [6.5, -0.5]
  - [6.5, 4.5]
- - [6.5, 6.5]
  - [10.5, 6.5]
- - [8.5, 14.5]
  - [13.5, 14.5]
- - [9.5, 6.5]
  - [9.5, 12.5]
- - [9.5, 14.5]
  - [9.5, 24.5]
- - [11.5, 6.5]
  - [13.5, 6.5]
- - [13.5, -0.5]
  - [13.5, 1.5]
- - [13.5, 2.5]
  - [13.5, 4.5]
- - [13.5, 6.5]
  - [13.5, 12.5]
- - [13.5, 14.5]
  - [13.5, 16.5]
- - [13.5, 17.5]
  - [13.5, 24.5]
- - [15.5, -0.5]
  - [15.5, 2.5]
- - [15.5, 3.5]
  - [15.5, 4.5]
- - [15.5, 4.5]
  - [22.5, 4.5]
- - [15.5, 6.5]
  - [15.5, 8.5]
- - [15.5, 6.5]
  - [26.5, 6.5]
- - [15.5, 9.5]
  - [15.5, 12.5]
- - [15.5, 12.5]
  - [20.5, 12.5]
- - [15.5, 14.5]
  - [15.5, 18.5]
- - [15.5, 14.5]
  - [28.5, 14.5]
- - [15.5, 19.5]
  - [15.5, 24.5]
- - [19.5, 6.5]
  - [19.5, 12.5]
- - [21.5, -0.5]
  - [21.5, 4.5]
- - [21.5, 12.5]
  - [38.5, 12.5]
- - [21.5, 14.5]
  - [21.5, 24.5]
- - [23.5, 4.5]
  - [30.5, 4.5]
- - [23.5, 6.5]
  - [23.5, 12.5]
- - [27.5, 6.5]
  - [35.5, 6.5]
- - [28.5, -0.5]
  - [28.5, 4.5]
- - [28.5, 14.5]
  - [28.5, 20.5]
- - [28.5, 21.5]
  - [28.5, 24.5]
- - [29.5, 6.5]
  - [29.5, 12.5]
- - [30.5, 14.5]
  - [30.5, 18.5]
- - [30.5, 14.5]
  - [38.5, 14.5]
- - [30.5, 19.5]
  - [30.5, 24.5]
- - [31.5, 4.5]
  - [33.5, 4.5]
- - [32.5, -0.5]
  - [32.5, 4.5]
- - [34.5, 4.5]
  - [38.5, 4.5]
- - [36.5, 6.5]
  - [38.5, 6.5]
- - [38.5, -0.5]
  - [38.5, 24.5]
objects:
- {id: door1, label: door, x: 1.0, y: 4.5}
- {id: door2, label: door, x: 13.5, y: 2.0}
- {id: door3, label: door, x: 15.5, y: 3.0}
- {id: door4, label: door, x: 23.0, y: 4.5}
- {id: door5, label: door, x: 31.0, y: 4.5}
- {id: door6, label: door, x: 34.0, y: 4.5}
- {id: door7, label: door, x: 2.0, y: 6.5}
- {id: door8, label: door, x: 6.0, y: 6.5}
- {id: door9, label: door, x: 11.0, y: 6.5}
- {id: door10, label: door, x: 15.5, y: 9.0}
- {id: door11, label: door, x: 21.0, y: 12.5}
- {id: door12, label: door, x: 27.0, y: 6.5}
- {id: door13, label: door, x: 36.0, y: 6.5}
- {id: door14, label: door, x: 3.0, y: 14.5}
- {id: door15, label: door, x: 8.0, y: 14.5}
- {id: door16, label: door, x: 13.5, y: 17.0}
- {id: door17, label: door, x: 15.5, y: 19.0}
- {id: door18, label: door, x: 28.5, y: 21.0}
- {id: door19, label: door, x: 30.5, y: 19.0}
- {id: intersection1, label: intersection, x: 14.5, y: 5.5}
- {id: intersection2, label: intersection, x: 14.5, y: 5.5}
- {id: intersection3, label: intersection, x: 14.5, y: 13.5}
- {id: intersection4, label: intersection, x: 14.5, y: 13.5}
- {id: intersection5, label: intersection, x: 29.5, y: 13.5}
- {id: water_fountain1, label: water fountain, x: 30.3, y: 20.0}
- {id: trash_can1, label: trash can, x: 22.0, y: 4.7}
- {id: whiteboard1, label: whiteboard, x: 0.0, y: 12.7}
- {id: mailbox1, label: mailbox, x: 15.3, y: 0.0}
- {id: phone1, label: phone, x: 8.0, y: 6.3}
- {id: cabinet1, label: cabinet, x: 28.7, y: 23.0}
- {id: elevator1, label: elevator, x: 24.0, y: 12.7}
- {id: stairs1, label: stairs, x: 15.3, y: 8.0}
- {id: stairs2, label: stairs, x: 12.0, y: 12.7}
- {id: couch1, label: couch, x: 15.3, y: 15.0}
- {id: window1, label: window, x: 33.0, y: -0.3}
- {id: window2, label: window, x: 30.0, y: -0.3}
- {id: window3, label: window, x: -0.3, y: 5.0}
- {id: desk1, label: desk, x: 2.019, y: 3.037}
- {id: cabinet2, label: cabinet, x: 4.141, y: 3.913}
- {id: desk2, label: desk, x: 9.828, y: 0.851}
- {id: cabinet3, label: cabinet, x: 7.931, y: 2.108}
- {id: refrigerator1, label: refrigerator, x: 21.062, y: 4.065}
- {id: microwave1, label: microwave, x: 17.157, y: 4.233}
- {id: table1, label: table, x: 18.956, y: 2.235}
- {id: desk3, label: desk, x: 22.851, y: 0.067}
- {id: cabinet4, label: cabinet, x: 27.819, y: 3.165}
- {id: table2, label: table, x: 29.918, y: 4.241}
- {id: cabinet5, label: cabinet, x: 30.865, y: 1.177}
- {id: whiteboard2, label: whiteboard, x: 29.84, y: 1.036}
- {id: desk4, label: desk, x: 37.084, y: 2.044}
- {id: cabinet6, label: cabinet, x: 38.04, y: 4.054}
- {id: table3, label: table, x: 2.89, y: 11.778}
- {id: whiteboard3, label: whiteboard, x: 3.98, y: 7.185}
- {id: desk5, label: desk, x: 6.005, y: 7.863}
- {id: cabinet7, label: cabinet, x: 4.922, y: 8.913}
- {id: desk6, label: desk, x: 11.831, y: 10.164}
- {id: cabinet8, label: cabinet, x: 13.223, y: 8.751}
- {id: desk7, label: desk, x: 18.93, y: 7.013}
- {id: cabinet9, label: cabinet, x: 19.214, y: 11.018}
- {id: desk8, label: desk, x: 22.159, y: 7.781}
- {id: cabinet10, label: cabinet, x: 22.12, y: 12.141}
- {id: desk9, label: desk, x: 24.056, y: 6.786}
- {id: cabinet11, label: cabinet, x: 23.951, y: 9.774}
- {id: desk10, label: desk, x: 32.121, y: 10.23}
- {id: cabinet12, label: cabinet, x: 30.016, y: 10.145}
- {id: desk11, label: desk, x: 3.829, y: 21.896}
- {id: cabinet13, label: cabinet, x: 1.864, y: 21.869}
- {id: couch2, label: couch, x: 9.15, y: 19.779}
- {id: couch3, label: couch, x: 8.823, y: 21.918}
- {id: table4, label: table, x: 6.927, y: 14.798}
- {id: desk12, label: desk, x: 10.916, y: 16.154}
- {id: cabinet14, label: cabinet, x: 13.015, y: 15.143}
- {id: table5, label: table, x: 21.225, y: 19.198}
- {id: whiteboard4, label: whiteboard, x: 19.873, y: 17.876}
- {id: desk13, label: desk, x: 35.8, y: 22.198}
- {id: cabinet15, label: cabinet, x: 31.199, y: 22.162}
regions:
- id: room1
  label: office
  polygon:
  - [-0.5, -0.5]
  - [6.5, -0.5]
  - [6.5, 4.5]
  - [-0.5, 4.5]
- id: room2
  label: office
  polygon:
  - [6.5, -0.5]
  - [13.5, -0.5]
  - [13.5, 4.5]
  - [6.5, 4.5]
- id: room3
  label: kitchen
  polygon:
  - [15.5, -0.5]
  - [21.5, -0.5]
  - [21.5, 4.5]
  - [15.5, 4.5]
- id: room4
  label: office
  polygon:
  - [21.5, -0.5]
  - [28.5, -0.5]
  - [28.5, 4.5]
  - [21.5, 4.5]
- id: room5
  label: lab
  polygon:
  - [28.5, -0.5]
  - [32.5, -0.5]
  - [32.5, 4.5]
  - [28.5, 4.5]
- id: room6
  label: office
  polygon:
  - [32.5, -0.5]
  - [38.5, -0.5]
  - [38.5, 4.5]
  - [32.5, 4.5]
- id: room7
  label: conference room
  polygon:
  - [-0.5, 6.5]
  - [4.5, 6.5]
  - [4.5, 12.5]
  - [-0.5, 12.5]
- id: room8
  label: office
  polygon:
  - [4.5, 6.5]
  - [9.5, 6.5]
  - [9.5, 12.5]
  - [4.5, 12.5]
- id: room9
  label: office
  polygon:
  - [9.5, 6.5]
  - [13.5, 6.5]
  - [13.5, 12.5]
  - [9.5, 12.5]
- id: room10
  label: office
  polygon:
  - [15.5, 6.5]
  - [19.5, 6.5]
  - [19.5, 12.5]
  - [15.5, 12.5]
- id: room11
  label: office
  polygon:
  - [19.5, 6.5]
  - [23.5, 6.5]
  - [23.5, 12.5]
  - [19.5, 12.5]
- id: room12
  label: office
  polygon:
  - [23.5, 6.5]
  - [29.5, 6.5]
  - [29.5, 12.5]
  - [23.5, 12.5]
- id: room13
  label: office
  polygon:
  - [29.5, 6.5]
  - [38.5, 6.5]
  - [38.5, 12.5]
  - [29.5, 12.5]
- id: room14
  label: office
  polygon:
  - [-0.5, 14.5]
  - [4.5, 14.5]
  - [4.5, 24.5]
  - [-0.5, 24.5]
- id: room15
  label: lounge
  polygon:
  - [4.5, 14.5]
  - [9.5, 14.5]
  - [9.5, 24.5]
  - [4.5, 24.5]
- id: room16
  label: office
  polygon:
  - [9.5, 14.5]
  - [13.5, 14.5]
  - [13.5, 24.5]
  - [9.5, 24.5]
- id: room17
  label: conference room
  polygon:
  - [15.5, 14.5]
  - [21.5, 14.5]
  - [21.5, 24.5]
  - [15.5, 24.5]
- id: room18
  label: bathroom
  polygon:
  - [21.5, 14.5]
  - [28.5, 14.5]
  - [28.5, 24.5]
  - [21.5, 24.5]
- id: room19
  label: office
  polygon:
  - [30.5, 14.5]
  - [38.5, 14.5]
  - [38.5, 24.5]
  - [30.5, 24.5]
- id: hall1
  label: hallway
  polygon:
  - [-0.5, 4.5]
  - [38.5, 4.5]
  - [38.5, 6.5]
  - [-0.5, 6.5]
- id: hall2
  label: hallway
  polygon:
  - [-0.5, 12.5]
  - [38.5, 12.5]
  - [38.5, 14.5]
  - [-0.5, 14.5]
- id: hall3
  label: hallway
  polygon:
  - [13.5, -0.5]
  - [15.5, -0.5]
  - [15.5, 4.5]
  - [13.5, 4.5]
- id: hall4
  label: hallway
  polygon:
  - [13.5, 6.5]
  - [15.5, 6.5]
  - [15.5, 12.5]
  - [13.5, 12.5]
- id: hall5
  label: hallway
  polygon:
  - [13.5, 14.5]
  - [15.5, 14.5]
  - [15.5, 24.5]
  - [13.5, 24.5]
- id: hall6
  label: hallway
  polygon:
  - [28.5, 14.5]
  - [30.5, 14.5]
  - [30.5, 24.5]
  - [28.5, 24.5]
places: {grid: 1.0}
