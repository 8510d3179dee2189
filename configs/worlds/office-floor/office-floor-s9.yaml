name: office-floor-s9
robot: {x: 22.0, y: 8.0, theta: 3.141593}
sensor: {range: 5.0, fov_deg: 120.0}
walls:
- - [-0.5, -0.5]
  - [-0.5, 26.5]
- - [-0.5, -0.5]
  - [33.5, -0.5]
- - [-0.5, 7.5]
  - [3.5, 7.5]
- - [-0.5, 9.5]
  - [24.5, 9.5]
- - [-0.5, 17.5]
  - [4.5, 17.5]
- - [-0.5, 19.5]
  - [0.5, 19.5]
- - [-0.5, 26.5]
  - [33.5, 26.5]
- - [1.5, 19.5]
  - [10.5, 19.5]
- - [3.5, 19.5]
  - [3.5, 26.5]
- - [4.5, 7.5]
  - [6.5, 7.5]
- - [5.5, -0.5]
  - [5.5, 7.5]
- - [5.5, 17.5]
  - [7.5, 17.5]
- - [6.5, 9.5]
  - [6.5, 17.5]
- - [7.5, 7.5]
  - [11.5, 7.5]
- - [8.5, 17.5]
  - [13.5, 17.5]
- - [9.5, -0.5]
  - [9.5, 7.5]
- - [10.5, 19.5]
  - [10.5, 23.5]
- - [10.5, 24.5]
  - [10.5, 26.5]
- - [11.5, 9.5]
  - [11.5, 17.5]
- - [12.5, 7.5]
  - [18.5, 7.5]
- - [12.5, 19.5]
  - [12.5, 23.5]
- - [12.5, 19.5]
  - [24.5, 19.5]
- - [12.5, 24.5]
  - [12.5, 26.5]
- - [13.5, -0.5]
  - [13.5, 7.5]
- - [14.5, 17.5]
  - [24.5, 17.5]
- - [17.5, 9.5]
  - [17.5, 17.5]
- - [19.5, 7.5]
  - [24.5, 7.5]
- - [19.5, 19.5]
  - [19.5, 26.5]
- - [20.5, -0.5]
  - [20.5, 7.5]
- - [24.5, -0.5]
  - [24.5, 0.5]
- - [24.5, 1.5]
  - [24.5, 7.5]
- - [24.5, 9.5]
  - [24.5, 12.5]
- - [24.5, 13.5]
  - [24.5, 17.5]
- - [24.5, 19.5]
  - [24.5, 22.5]
- - [24.5, 23.5]
  - [24.5, 26.5]
- - [26.5, -0.5]
  - [26.5, 2.5]
- - [26.5, 3.5]
  - [26.5, 7.5]
- - [26.5, 7.5]
  - [33.5, 7.5]
- - [26.5, 9.5]
  - [26.5, 15.5]
- - [26.5, 9.5]
  - [33.5, 9.5]
- - [26.5, 16.5]
  - [26.5, 17.5]
- - [26.5, 17.5]
  - [33.5, 17.5]
- - [26.5, 19.5]
  - [26.5, 20.5]
- - [26.5, 19.5]
  - [33.5, 19.5]
- - [26.5, 21.5]
  - [26.5, 26.5]
- - [33.5, -0.5]
  - [33.5, 26.5]
objects:
- {id: door1, label: door, x: 4.0, y: 7.5}
- {id: door2, label: door, x: 7.0, y: 7.5}
- {id: door3, label: door, x: 12.0, y: 7.5}
- {id: door4, label: door, x: 19.0, y: 7.5}
- {id: door5, label: door, x: 24.5, y: 1.0}
- {id: door6, label: door, x: 26.5, y: 3.0}
- {id: door7, label: door, x: 5.0, y: 17.5}
- {id: door8, label: door, x: 8.0, y: 17.5}
- {id: door9, label: door, x: 14.0, y: 17.5}
- {id: door10, label: door, x: 24.5, y: 13.0}
- {id: door11, label: door, x: 26.5, y: 16.0}
- {id: door12, label: door, x: 1.0, y: 19.5}
- {id: door13, label: door, x: 10.5, y: 24.0}
- {id: door14, label: door, x: 12.5, y: 24.0}
- {id: door15, label: door, x: 24.5, y: 23.0}
- {id: door16, label: door, x: 26.5, y: 21.0}
- {id: intersection1, label: intersection, x: 11.5, y: 18.5}
- {id: intersection2, label: intersection, x: 25.5, y: 8.5}
- {id: intersection3, label: intersection, x: 25.5, y: 8.5}
- {id: intersection4, label: intersection, x: 25.5, y: 18.5}
- {id: intersection5, label: intersection, x: 25.5, y: 18.5}
- {id: water_fountain1, label: water fountain, x: 29.0, y: 7.7}
- {id: water_fountain2, label: water fountain, x: -0.3, y: 8.0}
- {id: trash_can1, label: trash can, x: 26.3, y: 13.0}
- {id: trash_can2, label: trash can, x: 33.0, y: 19.3}
- {id: whiteboard1, label: whiteboard, x: 21.0, y: 7.7}
- {id: whiteboard2, label: whiteboard, x: 23.0, y: 7.7}
- {id: cabinet1, label: cabinet, x: 19.0, y: 19.3}
- {id: cabinet2, label: cabinet, x: 3.0, y: 17.7}
- {id: copier1, label: copier, x: 7.0, y: 19.3}
- {id: elevator1, label: elevator, x: 20.0, y: 7.7}
- {id: elevator2, label: elevator, x: 26.3, y: 2.0}
- {id: stairs1, label: stairs, x: 26.3, y: 15.0}
- {id: window1, label: window, x: 33.3, y: 7.0}
- {id: window2, label: window, x: 13.0, y: -0.3}
- {id: window3, label: window, x: -0.3, y: 16.0}
- {id: desk1, label: desk, x: 1.992, y: 1.883}
- {id: cabinet3, label: cabinet, x: 5.007, y: 0.894}
- {id: desk2, label: desk, x: 6.929, y: 0.913}
- {id: cabinet4, label: cabinet, x: 9.197, y: 0.034}
- {id: refrigerator1, label: refrigerator, x: 9.999, y: 1.009}
- {id: microwave1, label: microwave, x: 10.866, y: 6.051}
- {id: table1, label: table, x: 11.867, y: 1.097}
- {id: desk3, label: desk, x: 16.032, y: 2.175}
- {id: cabinet5, label: cabinet, x: 13.985, y: 6.081}
- {id: desk4, label: desk, x: 23.758, y: 6.186}
- {id: cabinet6, label: cabinet, x: 22.01, y: 2.933}
- {id: desk5, label: desk, x: 30.953, y: 0.874}
- {id: cabinet7, label: cabinet, x: 31.941, y: 1.106}
- {id: desk6, label: desk, x: 5.806, y: 11.14}
- {id: cabinet8, label: cabinet, x: -0.161, y: 13.186}
- {id: desk7, label: desk, x: 7.186, y: 15.082}
- {id: cabinet9, label: cabinet, x: 9.924, y: 15.023}
- {id: copier2, label: copier, x: 17.175, y: 15.838}
- {id: printer1, label: printer, x: 12.188, y: 10.992}
- {id: desk8, label: desk, x: 19.771, y: 15.011}
- {id: cabinet10, label: cabinet, x: 23.841, y: 14.027}
- {id: couch1, label: couch, x: 32.145, y: 11.201}
- {id: couch2, label: couch, x: 32.952, y: 15.777}
- {id: table2, label: table, x: 28.963, y: 13.821}
- {id: table3, label: table, x: 1.762, y: 24.976}
- {id: whiteboard3, label: whiteboard, x: 0.986, y: 25.89}
- {id: desk9, label: desk, x: 5.783, y: 24.964}
- {id: cabinet11, label: cabinet, x: 7.978, y: 23.121}
- {id: table4, label: table, x: 14.228, y: 22.993}
- {id: whiteboard4, label: whiteboard, x: 13.873, y: 20.144}
- {id: desk10, label: desk, x: 28.105, y: 23.248}
- {id: cabinet12, label: cabinet, x: 30.831, y: 22.952}
regions:
- id: room1
  label: office
  polygon:
  - [-0.5, -0.5]
  - [5.5, -0.5]
  - [5.5, 7.5]
  - [-0.5, 7.5]
- id: room2
  label: office
  polygon:
  - [5.5, -0.5]
  - [9.5, -0.5]
  - [9.5, 7.5]
  - [5.5, 7.5]
- id: room3
  label: kitchen
  polygon:
  - [9.5, -0.5]
  - [13.5, -0.5]
  - [13.5, 7.5]
  - [9.5, 7.5]
- id: room4
  label: office
  polygon:
  - [13.5, -0.5]
  - [20.5, -0.5]
  - [20.5, 7.5]
  - [13.5, 7.5]
- id: room5
  label: office
  polygon:
  - [20.5, -0.5]
  - [24.5, -0.5]
  - [24.5, 7.5]
  - [20.5, 7.5]
- id: room6
  label: office
  polygon:
  - [26.5, -0.5]
  - [33.5, -0.5]
  - [33.5, 7.5]
  - [26.5, 7.5]
- id: room7
  label: office
  polygon:
  - [-0.5, 9.5]
  - [6.5, 9.5]
  - [6.5, 17.5]
  - [-0.5, 17.5]
- id: room8
  label: office
  polygon:
  - [6.5, 9.5]
  - [11.5, 9.5]
  - [11.5, 17.5]
  - [6.5, 17.5]
- id: room9
  label: copy room
  polygon:
  - [11.5, 9.5]
  - [17.5, 9.5]
  - [17.5, 17.5]
  - [11.5, 17.5]
- id: room10
  label: office
  polygon:
  - [17.5, 9.5]
  - [24.5, 9.5]
  - [24.5, 17.5]
  - [17.5, 17.5]
- id: room11
  label: lounge
  polygon:
  - [26.5, 9.5]
  - [33.5, 9.5]
  - [33.5, 17.5]
  - [26.5, 17.5]
- id: room12
  label: conference room
  polygon:
  - [-0.5, 19.5]
  - [3.5, 19.5]
  - [3.5, 26.5]
  - [-0.5, 26.5]
- id: room13
  label: office
  polygon:
  - [3.5, 19.5]
  - [10.5, 19.5]
  - [10.5, 26.5]
  - [3.5, 26.5]
- id: room14
  label: conference room
  polygon:
  - [12.5, 19.5]
  - [19.5, 19.5]
  - [19.5, 26.5]
  - [12.5, 26.5]
- id: room15
  label: bathroom
  polygon:
  - [19.5, 19.5]
  - [24.5, 19.5]
  - [24.5, 26.5]
  - [19.5, 26.5]
- id: room16
  label: office
  polygon:
  - [26.5, 19.5]
  - [33.5, 19.5]
  - [33.5, 26.5]
  - [26.5, 26.5]
- id: hall1
  label: hallway
  polygon:
  - [-0.5, 7.5]
  - [33.5, 7.5]
  - [33.5, 9.5]
  - [-0.5, 9.5]
- id: hall2
  label: hallway
  polygon:
  - [-0.5, 17.5]
  - [33.5, 17.5]
  - [33.5, 19.5]
  - [-0.5, 19.5]
- id: hall3
  label: hallway
  polygon:
  - [10.5, 19.5]
  - [12.5, 19.5]
  - [12.5, 26.5]
  - [10.5, 26.5]
- id: hall4
  label: hallway
  polygon:
  - [24.5, -0.5]
  - [26.5, -0.5]
  - [26.5, 7.5]
  - [24.5, 7.5]
- id: hall5
  label: hallway
  polygon:
  - [24.5, 9.5]
  - [26.5, 9.5]
  - [26.5, 17.5]
  - [24.5, 17.5]
- id: hall6
  label: hallway
  polygon:
  - [24.5, 19.5]
  - [26.5, 19.5]
  - [26.5, 26.5]
  - [24.5, 26.5]
places: {grid: 1.0}
