name: office-floor-s3
robot: {x: 19.0, y: 11.0, theta: 3.141593}
sensor: {range: 5.0, fov_deg: 120.0}
walls:
- - [-0.5, -0.5]
  - [-0.5, 19.5]
- - [-0.5, -0.5]
  - [37.5, -0.5]
- - [-0.5, 9.5]
  - [0.5, 9.5]
- - [-0.5, 11.5]
  - [1.5, 11.5]
- - [-0.5, 19.5]
  - [37.5, 19.5]
- - [1.5, 9.5]
  - [5.5, 9.5]
- - [2.5, 11.5]
  - [11.5, 11.5]
- - [3.5, -0.5]
  - [3.5, 9.5]
- - [6.5, 9.5]
  - [11.5, 9.5]
- - [6.5, 11.5]
  - [6.5, 19.5]
- - [7.5, -0.5]
  - [7.5, 9.5]
- - [11.5, -0.5]
  - [11.5, 3.5]
- - [11.5, 4.5]
  - [11.5, 9.5]
- - [11.5, 11.5]
  - [11.5, 14.5]
- - [11.5, 15.5]
  - [11.5, 19.5]
- - [13.5, -0.5]
  - [13.5, 4.5]
- - [13.5, 5.5]
  - [13.5, 9.5]
- - [13.5, 9.5]
  - [22.5, 9.5]
- - [13.5, 11.5]
  - [13.5, 17.5]
- - [13.5, 11.5]
  - [20.5, 11.5]
- - [13.5, 18.5]
  - [13.5, 19.5]
- - [18.5, -0.5]
  - [18.5, 9.5]
- - [19.5, 11.5]
  - [19.5, 19.5]
- - [21.5, 11.5]
  - [26.5, 11.5]
- - [22.5, -0.5]
  - [22.5, 3.5]
- - [22.5, 4.5]
  - [22.5, 9.5]
- - [24.5, -0.5]
  - [24.5, 5.5]
- - [24.5, 6.5]
  - [24.5, 9.5]
- - [24.5, 9.5]
  - [35.5, 9.5]
- - [25.5, 11.5]
  - [25.5, 19.5]
- - [27.5, 11.5]
  - [35.5, 11.5]
- - [28.5, -0.5]
  - [28.5, 9.5]
- - [32.5, 11.5]
  - [32.5, 19.5]
- - [36.5, 9.5]
  - [37.5, 9.5]
- - [36.5, 11.5]
  - [37.5, 11.5]
- - [37.5, -0.5]
  - [37.5, 19.5]
objects:
- {id: door1, label: door, x: 1.0, y: 9.5}
- {id: door2, label: door, x: 6.0, y: 9.5}
- {id: door3, label: door, x: 11.5, y: 4.0}
- {id: door4, label: door, x: 13.5, y: 5.0}
- {id: door5, label: door, x: 22.5, y: 4.0}
- {id: door6, label: door, x: 24.5, y: 6.0}
- {id: door7, label: door, x: 36.0, y: 9.5}
- {id: door8, label: door, x: 2.0, y: 11.5}
- {id: door9, label: door, x: 11.5, y: 15.0}
- {id: door10, label: door, x: 13.5, y: 18.0}
- {id: door11, label: door, x: 21.0, y: 11.5}
- {id: door12, label: door, x: 27.0, y: 11.5}
- {id: door13, label: door, x: 36.0, y: 11.5}
- {id: intersection1, label: intersection, x: 12.5, y: 10.5}
- {id: intersection2, label: intersection, x: 12.5, y: 10.5}
- {id: intersection3, label: intersection, x: 23.5, y: 10.5}
- {id: water_fountain1, label: water fountain, x: 28.0, y: 9.7}
- {id: water_fountain2, label: water fountain, x: 28.0, y: 11.3}
- {id: trash_can1, label: trash can, x: 22.0, y: 11.3}
- {id: whiteboard1, label: whiteboard, x: 11.7, y: 7.0}
- {id: mailbox1, label: mailbox, x: 14.0, y: 11.3}
- {id: phone1, label: phone, x: 34.0, y: 9.7}
- {id: elevator1, label: elevator, x: 13.3, y: 8.0}
- {id: stairs1, label: stairs, x: 37.0, y: 9.7}
- {id: stairs2, label: stairs, x: 11.7, y: 16.0}
- {id: window1, label: window, x: 19.0, y: 19.3}
- {id: window2, label: window, x: 37.3, y: 15.0}
- {id: window3, label: window, x: 37.3, y: 12.0}
- {id: window4, label: window, x: 37.3, y: 8.0}
- {id: desk1, label: desk, x: 2.108, y: 6.852}
- {id: cabinet1, label: cabinet, x: -0.059, y: 8.25}
- {id: refrigerator1, label: refrigerator, x: 7.798, y: 2.051}
- {id: microwave1, label: microwave, x: 8.199, y: -0.045}
- {id: table1, label: table, x: 11.239, y: 8.942}
- {id: desk2, label: desk, x: 16.994, y: 9.171}
- {id: cabinet2, label: cabinet, x: 15.021, y: 0.836}
- {id: desk3, label: desk, x: 19.12, y: -0.199}
- {id: cabinet3, label: cabinet, x: 20.903, y: 4.114}
- {id: desk4, label: desk, x: 29.899, y: 5.1}
- {id: cabinet4, label: cabinet, x: 30.82, y: 8.141}
- {id: desk5, label: desk, x: 0.999, y: 16.238}
- {id: cabinet5, label: cabinet, x: 5.989, y: 17.965}
- {id: table2, label: table, x: 7.044, y: 11.774}
- {id: whiteboard2, label: whiteboard, x: 9.948, y: 15.92}
- {id: couch1, label: couch, x: 18.761, y: 16.868}
- {id: couch2, label: couch, x: 15.837, y: 12.145}
- {id: table3, label: table, x: 19.095, y: 15.114}
- {id: desk6, label: desk, x: 24.767, y: 16.001}
- {id: cabinet6, label: cabinet, x: 24.816, y: 12.034}
- {id: desk7, label: desk, x: 30.204, y: 18.201}
- {id: cabinet7, label: cabinet, x: 26.842, y: 18.78}
- {id: desk8, label: desk, x: 32.963, y: 14.047}
- {id: cabinet8, label: cabinet, x: 34.891, y: 15.206}
regions:
- id: room1
  label: office
  polygon:
  - [-0.5, -0.5]
  - [3.5, -0.5]
  - [3.5, 9.5]
  - [-0.5, 9.5]
- id: room2
  label: bathroom
  polygon:
  - [3.5, -0.5]
  - [7.5, -0.5]
  - [7.5, 9.5]
  - [3.5, 9.5]
- id: room3
  label: kitchen
  polygon:
  - [7.5, -0.5]
  - [11.5, -0.5]
  - [11.5, 9.5]
  - [7.5, 9.5]
- id: room4
  label: office
  polygon:
  - [13.5, -0.5]
  - [18.5, -0.5]
  - [18.5, 9.5]
  - [13.5, 9.5]
- id: room5
  label: office
  polygon:
  - [18.5, -0.5]
  - [22.5, -0.5]
  - [22.5, 9.5]
  - [18.5, 9.5]
- id: room6
  label: bathroom
  polygon:
  - [24.5, -0.5]
  - [28.5, -0.5]
  - [28.5, 9.5]
  - [24.5, 9.5]
- id: room7
  label: office
  polygon:
  - [28.5, -0.5]
  - [37.5, -0.5]
  - [37.5, 9.5]
  - [28.5, 9.5]
- id: room8
  label: office
  polygon:
  - [-0.5, 11.5]
  - [6.5, 11.5]
  - [6.5, 19.5]
  - [-0.5, 19.5]
- id: room9
  label: conference room
  polygon:
  - [6.5, 11.5]
  - [11.5, 11.5]
  - [11.5, 19.5]
  - [6.5, 19.5]
- id: room10
  label: lounge
  polygon:
  - [13.5, 11.5]
  - [19.5, 11.5]
  - [19.5, 19.5]
  - [13.5, 19.5]
- id: room11
  label: office
  polygon:
  - [19.5, 11.5]
  - [25.5, 11.5]
  - [25.5, 19.5]
  - [19.5, 19.5]
- id: room12
  label: office
  polygon:
  - [25.5, 11.5]
  - [32.5, 11.5]
  - [32.5, 19.5]
  - [25.5, 19.5]
- id: room13
  label: office
  polygon:
  - [32.5, 11.5]
  - [37.5, 11.5]
  - [37.5, 19.5]
  - [32.5, 19.5]
- id: hall1
  label: hallway
  polygon:
  - [-0.5, 9.5]
  - [37.5, 9.5]
  - [37.5, 11.5]
  - [-0.5, 11.5]
- id: hall2
  label: hallway
  polygon:
  - [11.5, -0.5]
  - [13.5, -0.5]
  - [13.5, 9.5]
  - [11.5, 9.5]
- id: hall3
  label: hallway
  polygon:
  - [11.5, 11.5]
  - [13.5, 11.5]
  - [13.5, 19.5]
  - [11.5, 19.5]
- id: hall4
  label: hallway
  polygon:
  - [22.5, -0.5]
  - [24.5, -0.5]
  - [24.5, 9.5]
  - [22.5, 9.5]
places: {grid: 1.0}
