name: office-floor-s4
robot: {x: 6.0, y: 11.0, theta: 0.0}
sensor: {range: 5.0, fov_deg: 120.0}
walls:
- - [-0.5, -0.5]
  - [-0.5, 27.5]
- - [-0.5, -0.5]
  - [36.5, -0.5]
- - [-0.5, 10.5]
  - [7.5, 10.5]
- - [-0.5, 12.5]
  - [0.5, 12.5]
- - [-0.5, 17.5]
  - [16.5, 17.5]
- - [-0.5, 19.5]
  - [4.5, 19.5]
- - [-0.5, 27.5]
  - [36.5, 27.5]
- - [1.5, 12.5]
  - [6.5, 12.5]
- - [3.5, 12.5]
  - [3.5, 17.5]
- - [5.5, 19.5]
  - [7.5, 19.5]
- - [7.5, -0.5]
  - [7.5, 8.5]
- - [7.5, 9.5]
  - [7.5, 10.5]
- - [7.5, 12.5]
  - [13.5, 12.5]
- - [7.5, 19.5]
  - [7.5, 27.5]
- - [9.5, -0.5]
  - [9.5, 3.5]
- - [9.5, 4.5]
  - [9.5, 10.5]
- - [9.5, 10.5]
  - [17.5, 10.5]
- - [9.5, 12.5]
  - [9.5, 17.5]
- - [9.5, 19.5]
  - [9.5, 27.5]
- - [9.5, 19.5]
  - [13.5, 19.5]
- - [14.5, 12.5]
  - [16.5, 12.5]
- - [14.5, 19.5]
  - [16.5, 19.5]
- - [15.5, -0.5]
  - [15.5, 10.5]
- - [16.5, 12.5]
  - [16.5, 17.5]
- - [16.5, 19.5]
  - [16.5, 27.5]
- - [18.5, 10.5]
  - [25.5, 10.5]
- - [18.5, 12.5]
  - [18.5, 17.5]
- - [18.5, 12.5]
  - [21.5, 12.5]
- - [18.5, 17.5]
  - [34.5, 17.5]
- - [18.5, 19.5]
  - [18.5, 22.5]
- - [18.5, 19.5]
  - [27.5, 19.5]
- - [18.5, 23.5]
  - [18.5, 27.5]
- - [22.5, -0.5]
  - [22.5, 10.5]
- - [22.5, 12.5]
  - [25.5, 12.5]
- - [22.5, 19.5]
  - [22.5, 27.5]
- - [23.5, 12.5]
  - [23.5, 17.5]
- - [26.5, 10.5]
  - [29.5, 10.5]
- - [26.5, 12.5]
  - [36.5, 12.5]
- - [27.5, 19.5]
  - [27.5, 22.5]
- - [27.5, 23.5]
  - [27.5, 27.5]
- - [28.5, -0.5]
  - [28.5, 10.5]
- - [28.5, 12.5]
  - [28.5, 17.5]
- - [29.5, 19.5]
  - [29.5, 25.5]
- - [29.5, 19.5]
  - [36.5, 19.5]
- - [29.5, 26.5]
  - [29.5, 27.5]
- - [30.5, 10.5]
  - [34.5, 10.5]
- - [32.5, -0.5]
  - [32.5, 10.5]
- - [35.5, 10.5]
  - [36.5, 10.5]
- - [35.5, 17.5]
  - [36.5, 17.5]
- - [36.5, -0.5]
  - [36.5, 27.5]
objects:
- {id: door1, label: door, x: 7.5, y: 9.0}
- {id: door2, label: door, x: 9.5, y: 4.0}
- {id: door3, label: door, x: 18.0, y: 10.5}
- {id: door4, label: door, x: 26.0, y: 10.5}
- {id: door5, label: door, x: 30.0, y: 10.5}
- {id: door6, label: door, x: 35.0, y: 10.5}
- {id: door7, label: door, x: 1.0, y: 12.5}
- {id: door8, label: door, x: 7.0, y: 12.5}
- {id: door9, label: door, x: 14.0, y: 12.5}
- {id: door10, label: door, x: 22.0, y: 12.5}
- {id: door11, label: door, x: 26.0, y: 12.5}
- {id: door12, label: door, x: 35.0, y: 17.5}
- {id: door13, label: door, x: 5.0, y: 19.5}
- {id: door14, label: door, x: 14.0, y: 19.5}
- {id: door15, label: door, x: 18.5, y: 23.0}
- {id: door16, label: door, x: 27.5, y: 23.0}
- {id: door17, label: door, x: 29.5, y: 26.0}
- {id: intersection1, label: intersection, x: 8.5, y: 11.5}
- {id: intersection2, label: intersection, x: 8.5, y: 18.5}
- {id: intersection3, label: intersection, x: 17.5, y: 11.5}
- {id: intersection4, label: intersection, x: 17.5, y: 18.5}
- {id: intersection5, label: intersection, x: 17.5, y: 18.5}
- {id: intersection6, label: intersection, x: 28.5, y: 18.5}
- {id: water_fountain1, label: water fountain, x: 29.3, y: 20.0}
- {id: trash_can1, label: trash can, x: 33.0, y: 17.7}
- {id: trash_can2, label: trash can, x: 36.0, y: 19.3}
- {id: trash_can3, label: trash can, x: 2.0, y: 10.7}
- {id: whiteboard1, label: whiteboard, x: 23.0, y: 12.3}
- {id: whiteboard2, label: whiteboard, x: 27.0, y: 12.3}
- {id: tank1, label: tank, x: 31.0, y: 17.7}
- {id: phone1, label: phone, x: 22.0, y: 10.7}
- {id: elevator1, label: elevator, x: 20.0, y: 17.7}
- {id: stairs1, label: stairs, x: 6.0, y: 12.3}
- {id: stairs2, label: stairs, x: 19.0, y: 10.7}
- {id: window1, label: window, x: 35.0, y: -0.3}
- {id: window2, label: window, x: 27.0, y: -0.3}
- {id: window3, label: window, x: 31.0, y: 27.3}
- {id: desk1, label: desk, x: 5.778, y: 3.142}
- {id: cabinet1, label: cabinet, x: 0.036, y: 7.918}
- {id: desk2, label: desk, x: 10.783, y: 5.98}
- {id: cabinet2, label: cabinet, x: 15.09, y: 8.756}
- {id: desk3, label: desk, x: 19.83, y: 1.169}
- {id: cabinet3, label: cabinet, x: 17.057, y: 5.803}
- {id: desk4, label: desk, x: 23.885, y: 4.141}
- {id: cabinet4, label: cabinet, x: 25.243, y: 8.212}
- {id: desk5, label: desk, x: 28.824, y: 8.788}
- {id: cabinet5, label: cabinet, x: 31.043, y: 5.963}
- {id: couch1, label: couch, x: 35.868, y: 3.95}
- {id: couch2, label: couch, x: 35.956, y: 5.769}
- {id: table1, label: table, x: 34.979, y: 3.222}
- {id: desk6, label: desk, x: 2.134, y: 15.15}
- {id: cabinet6, label: cabinet, x: -0.065, y: 13.959}
- {id: desk7, label: desk, x: 8.063, y: 13.153}
- {id: cabinet7, label: cabinet, x: 8.814, y: 17.079}
- {id: desk8, label: desk, x: 15.05, y: 15.899}
- {id: cabinet8, label: cabinet, x: 16.25, y: 16.056}
- {id: desk9, label: desk, x: 18.969, y: 15.015}
- {id: cabinet9, label: cabinet, x: 22.128, y: 14.125}
- {id: desk10, label: desk, x: 25.812, y: 15.068}
- {id: cabinet10, label: cabinet, x: 28.032, y: 15.162}
- {id: table2, label: table, x: 1.827, y: 19.916}
- {id: whiteboard3, label: whiteboard, x: 5.944, y: 21.917}
- {id: refrigerator1, label: refrigerator, x: 21.167, y: 23.109}
- {id: microwave1, label: microwave, x: 21.857, y: 24.986}
- {id: table3, label: table, x: 19.218, y: 19.809}
- {id: desk11, label: desk, x: 24.793, y: 21.064}
- {id: cabinet11, label: cabinet, x: 22.759, y: 23.24}
- {id: table4, label: table, x: 31.23, y: 22.146}
- {id: whiteboard4, label: whiteboard, x: 33.976, y: 22.754}
regions:
- id: room1
  label: office
  polygon:
  - [-0.5, -0.5]
  - [7.5, -0.5]
  - [7.5, 10.5]
  - [-0.5, 10.5]
- id: room2
  label: office
  polygon:
  - [9.5, -0.5]
  - [15.5, -0.5]
  - [15.5, 10.5]
  - [9.5, 10.5]
- id: room3
  label: office
  polygon:
  - [15.5, -0.5]
  - [22.5, -0.5]
  - [22.5, 10.5]
  - [15.5, 10.5]
- id: room4
  label: office
  polygon:
  - [22.5, -0.5]
  - [28.5, -0.5]
  - [28.5, 10.5]
  - [22.5, 10.5]
- id: room5
  label: office
  polygon:
  - [28.5, -0.5]
  - [32.5, -0.5]
  - [32.5, 10.5]
  - [28.5, 10.5]
- id: room6
  label: lounge
  polygon:
  - [32.5, -0.5]
  - [36.5, -0.5]
  - [36.5, 10.5]
  - [32.5, 10.5]
- id: room7
  label: office
  polygon:
  - [-0.5, 12.5]
  - [3.5, 12.5]
  - [3.5, 17.5]
  - [-0.5, 17.5]
- id: room8
  label: office
  polygon:
  - [3.5, 12.5]
  - [9.5, 12.5]
  - [9.5, 17.5]
  - [3.5, 17.5]
- id: room9
  label: office
  polygon:
  - [9.5, 12.5]
  - [16.5, 12.5]
  - [16.5, 17.5]
  - [9.5, 17.5]
- id: room10
  label: office
  polygon:
  - [18.5, 12.5]
  - [23.5, 12.5]
  - [23.5, 17.5]
  - [18.5, 17.5]
- id: room11
  label: office
  polygon:
  - [23.5, 12.5]
  - [28.5, 12.5]
  - [28.5, 17.5]
  - [23.5, 17.5]
- id: room12
  label: bathroom
  polygon:
  - [28.5, 12.5]
  - [36.5, 12.5]
  - [36.5, 17.5]
  - [28.5, 17.5]
- id: room13
  label: conference room
  polygon:
  - [-0.5, 19.5]
  - [7.5, 19.5]
  - [7.5, 27.5]
  - [-0.5, 27.5]
- id: room14
  label: bathroom
  polygon:
  - [9.5, 19.5]
  - [16.5, 19.5]
  - [16.5, 27.5]
  - [9.5, 27.5]
- id: room15
  label: kitchen
  polygon:
  - [18.5, 19.5]
  - [22.5, 19.5]
  - [22.5, 27.5]
  - [18.5, 27.5]
- id: room16
  label: office
  polygon:
  - [22.5, 19.5]
  - [27.5, 19.5]
  - [27.5, 27.5]
  - [22.5, 27.5]
- id: room17
  label: conference room
  polygon:
  - [29.5, 19.5]
  - [36.5, 19.5]
  - [36.5, 27.5]
  - [29.5, 27.5]
- id: hall1
  label: hallway
  polygon:
  - [-0.5, 10.5]
  - [36.5, 10.5]
  - [36.5, 12.5]
  - [-0.5, 12.5]
- id: hall2
  label: hallway
  polygon:
  - [-0.5, 17.5]
  - [36.5, 17.5]
  - [36.5, 19.5]
  - [-0.5, 19.5]
- id: hall3
  label: hallway
  polygon:
  - [7.5, -0.5]
  - [9.5, -0.5]
  - [9.5, 10.5]
  - [7.5, 10.5]
- id: hall4
  label: hallway
  polygon:
  - [7.5, 19.5]
  - [9.5, 19.5]
  - [9.5, 27.5]
  - [7.5, 27.5]
- id: hall5
  label: hallway
  polygon:
  - [16.5, 12.5]
  - [18.5, 12.5]
  - [18.5, 17.5]
  - [16.5, 17.5]
- id: hall6
  label: hallway
  polygon:
  - [16.5, 19.5]
  - [18.5, 19.5]
  - [18.5, 27.5]
  - [16.5, 27.5]
- id: hall7
  label: hallway
  polygon:
  - [27.5, 19.5]
  - [29.5, 19.5]
  - [29.5, 27.5]
  - [27.5, 27.5]
places: {grid: 1.0}
