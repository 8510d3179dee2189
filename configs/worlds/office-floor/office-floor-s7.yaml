name: office-floor-s7
robot: {x: 11.0, y: 16.0, theta: 1.570796}
sensor: {range: 5.0, fov_deg: 120.0}
walls:
- - [-0.5, -0.5]
  - [-0.5, 24.5]
- - [-0.5, -0.5]
  - [39.5, -0.5]
- - [-0.5, 7.5]
  - [3.5, 7.5]
- - [-0.5, 9.5]
  - [0.5, 9.5]
- - [-0.5, 15.5]
  - [8.5, 15.5]
- - [-0.5, 17.5]
  - [7.5, 17.5]
- - [-0.5, 24.5]
  - [39.5, 24.5]
- - [1.5, 9.5]
  - [13.5, 9.5]
- - [4.5, 7.5]
  - [9.5, 7.5]
- - [5.5, -0.5]
  - [5.5, 7.5]
- - [6.5, 9.5]
  - [6.5, 15.5]
- - [7.5, 17.5]
  - [7.5, 18.5]
- - [7.5, 19.5]
  - [7.5, 24.5]
- - [9.5, 15.5]
  - [19.5, 15.5]
- - [9.5, 17.5]
  - [9.5, 24.5]
- - [9.5, 17.5]
  - [12.5, 17.5]
- - [10.5, 7.5]
  - [19.5, 7.5]
- - [12.5, -0.5]
  - [12.5, 7.5]
- - [12.5, 9.5]
  - [12.5, 15.5]
- - [13.5, 17.5]
  - [19.5, 17.5]
- - [14.5, 9.5]
  - [19.5, 9.5]
- - [14.5, 17.5]
  - [14.5, 24.5]
- - [19.5, -0.5]
  - [19.5, 1.5]
- - [19.5, 2.5]
  - [19.5, 7.5]
- - [19.5, 9.5]
  - [19.5, 15.5]
- - [19.5, 17.5]
  - [19.5, 18.5]
- - [19.5, 19.5]
  - [19.5, 24.5]
- - [21.5, -0.5]
  - [21.5, 7.5]
- - [21.5, 7.5]
  - [26.5, 7.5]
- - [21.5, 9.5]
  - [21.5, 15.5]
- - [21.5, 9.5]
  - [26.5, 9.5]
- - [21.5, 15.5]
  - [26.5, 15.5]
- - [21.5, 17.5]
  - [21.5, 18.5]
- - [21.5, 17.5]
  - [26.5, 17.5]
- - [21.5, 19.5]
  - [21.5, 24.5]
- - [26.5, -0.5]
  - [26.5, 5.5]
- - [26.5, 6.5]
  - [26.5, 7.5]
- - [26.5, 9.5]
  - [26.5, 10.5]
- - [26.5, 11.5]
  - [26.5, 15.5]
- - [26.5, 17.5]
  - [26.5, 24.5]
- - [28.5, -0.5]
  - [28.5, 4.5]
- - [28.5, 5.5]
  - [28.5, 7.5]
- - [28.5, 7.5]
  - [34.5, 7.5]
- - [28.5, 9.5]
  - [28.5, 11.5]
- - [28.5, 9.5]
  - [39.5, 9.5]
- - [28.5, 12.5]
  - [28.5, 15.5]
- - [28.5, 15.5]
  - [37.5, 15.5]
- - [28.5, 17.5]
  - [28.5, 24.5]
- - [28.5, 17.5]
  - [29.5, 17.5]
- - [30.5, 17.5]
  - [36.5, 17.5]
- - [33.5, -0.5]
  - [33.5, 7.5]
- - [35.5, 7.5]
  - [39.5, 7.5]
- - [35.5, 9.5]
  - [35.5, 15.5]
- - [35.5, 17.5]
  - [35.5, 24.5]
- - [37.5, 17.5]
  - [39.5, 17.5]
- - [38.5, 15.5]
  - [39.5, 15.5]
- - [39.5, -0.5]
  - [39.5, 24.5]
objects:
- {id: door1, label: door, x: 4.0, y: 7.5}
- {id: door2, label: door, x: 10.0, y: 7.5}
- {id: door3, label: door, x: 19.5, y: 2.0}
- {id: door4, label: door, x: 26.5, y: 6.0}
- {id: door5, label: door, x: 28.5, y: 5.0}
- {id: door6, label: door, x: 35.0, y: 7.5}
- {id: door7, label: door, x: 1.0, y: 9.5}
- {id: door8, label: door, x: 9.0, y: 15.5}
- {id: door9, label: door, x: 14.0, y: 9.5}
- {id: door10, label: door, x: 26.5, y: 11.0}
- {id: door11, label: door, x: 28.5, y: 12.0}
- {id: door12, label: door, x: 38.0, y: 15.5}
- {id: door13, label: door, x: 7.5, y: 19.0}
- {id: door14, label: door, x: 13.0, y: 17.5}
- {id: door15, label: door, x: 19.5, y: 19.0}
- {id: door16, label: door, x: 21.5, y: 19.0}
- {id: door17, label: door, x: 30.0, y: 17.5}
- {id: door18, label: door, x: 37.0, y: 17.5}
- {id: intersection1, label: intersection, x: 8.5, y: 16.5}
- {id: intersection2, label: intersection, x: 20.5, y: 8.5}
- {id: intersection3, label: intersection, x: 20.5, y: 8.5}
- {id: intersection4, label: intersection, x: 20.5, y: 16.5}
- {id: intersection5, label: intersection, x: 20.5, y: 16.5}
- {id: intersection6, label: intersection, x: 27.5, y: 8.5}
- {id: intersection7, label: intersection, x: 27.5, y: 8.5}
- {id: intersection8, label: intersection, x: 27.5, y: 16.5}
- {id: intersection9, label: intersection, x: 27.5, y: 16.5}
- {id: water_fountain1, label: water fountain, x: 19.7, y: 23.0}
- {id: trash_can1, label: trash can, x: 26.7, y: 21.0}
- {id: trash_can2, label: trash can, x: 29.0, y: 9.3}
- {id: trash_can3, label: trash can, x: 7.7, y: 20.0}
- {id: whiteboard1, label: whiteboard, x: 21.3, y: 15.0}
- {id: tank1, label: tank, x: 5.0, y: 15.7}
- {id: phone1, label: phone, x: 24.0, y: 17.3}
- {id: cabinet1, label: cabinet, x: 26.7, y: 1.0}
- {id: cabinet2, label: cabinet, x: 33.0, y: 15.7}
- {id: elevator1, label: elevator, x: 28.3, y: 13.0}
- {id: stairs1, label: stairs, x: 5.0, y: 17.3}
- {id: couch1, label: couch, x: 34.0, y: 17.3}
- {id: window1, label: window, x: -0.3, y: 19.0}
- {id: window2, label: window, x: -0.3, y: 2.0}
- {id: window3, label: window, x: -0.3, y: 10.0}
- {id: couch2, label: couch, x: 1.832, y: 6.984}
- {id: couch3, label: couch, x: 1.12, y: 1.985}
- {id: table1, label: table, x: 0.877, y: 4.176}
- {id: desk1, label: desk, x: 11.049, y: 4.815}
- {id: cabinet3, label: cabinet, x: 5.94, y: 2.022}
- {id: desk2, label: desk, x: 14.173, y: 2.234}
- {id: cabinet4, label: cabinet, x: 17.894, y: 2.015}
- {id: desk3, label: desk, x: 25.172, y: 5.215}
- {id: cabinet5, label: cabinet, x: 21.758, y: 4.067}
- {id: table2, label: table, x: 31.795, y: 4.051}
- {id: whiteboard2, label: whiteboard, x: 28.854, y: 6.775}
- {id: desk4, label: desk, x: 0.93, y: 13.105}
- {id: cabinet6, label: cabinet, x: 2.014, y: 13.945}
- {id: copier1, label: copier, x: 11.242, y: 10.821}
- {id: printer1, label: printer, x: 9.947, y: 13.839}
- {id: desk5, label: desk, x: 17.923, y: 13.918}
- {id: cabinet7, label: cabinet, x: 13.97, y: 15.076}
- {id: desk6, label: desk, x: 25.218, y: 9.898}
- {id: cabinet8, label: cabinet, x: 23.827, y: 12.135}
- {id: desk7, label: desk, x: 34.188, y: 14.102}
- {id: cabinet9, label: cabinet, x: 33.807, y: 10.954}
- {id: desk8, label: desk, x: 36.07, y: 15.136}
- {id: cabinet10, label: cabinet, x: 35.896, y: 10.945}
- {id: table3, label: table, x: 4.766, y: 24.06}
- {id: whiteboard3, label: whiteboard, x: 0.157, y: 23.801}
- {id: desk9, label: desk, x: 10.239, y: 23.18}
- {id: cabinet11, label: cabinet, x: 11.175, y: 20.012}
- {id: desk10, label: desk, x: 17.145, y: 23.218}
- {id: cabinet12, label: cabinet, x: 14.955, y: 17.796}
- {id: desk11, label: desk, x: 23.151, y: 21.939}
- {id: cabinet13, label: cabinet, x: 24.919, y: 18.894}
- {id: refrigerator1, label: refrigerator, x: 34.91, y: 23.211}
- {id: microwave1, label: microwave, x: 29.239, y: 20.226}
- {id: table4, label: table, x: 30.128, y: 18.797}
regions:
- id: room1
  label: lounge
  polygon:
  - [-0.5, -0.5]
  - [5.5, -0.5]
  - [5.5, 7.5]
  - [-0.5, 7.5]
- id: room2
  label: office
  polygon:
  - [5.5, -0.5]
  - [12.5, -0.5]
  - [12.5, 7.5]
  - [5.5, 7.5]
- id: room3
  label: office
  polygon:
  - [12.5, -0.5]
  - [19.5, -0.5]
  - [19.5, 7.5]
  - [12.5, 7.5]
- id: room4
  label: office
  polygon:
  - [21.5, -0.5]
  - [26.5, -0.5]
  - [26.5, 7.5]
  - [21.5, 7.5]
- id: room5
  label: conference room
  polygon:
  - [28.5, -0.5]
  - [33.5, -0.5]
  - [33.5, 7.5]
  - [28.5, 7.5]
- id: room6
  label: bathroom
  polygon:
  - [33.5, -0.5]
  - [39.5, -0.5]
  - [39.5, 7.5]
  - [33.5, 7.5]
- id: room7
  label: office
  polygon:
  - [-0.5, 9.5]
  - [6.5, 9.5]
  - [6.5, 15.5]
  - [-0.5, 15.5]
- id: room8
  label: copy room
  polygon:
  - [6.5, 9.5]
  - [12.5, 9.5]
  - [12.5, 15.5]
  - [6.5, 15.5]
- id: room9
  label: office
  polygon:
  - [12.5, 9.5]
  - [19.5, 9.5]
  - [19.5, 15.5]
  - [12.5, 15.5]
- id: room10
  label: office
  polygon:
  - [21.5, 9.5]
  - [26.5, 9.5]
  - [26.5, 15.5]
  - [21.5, 15.5]
- id: room11
  label: office
  polygon:
  - [28.5, 9.5]
  - [35.5, 9.5]
  - [35.5, 15.5]
  - [28.5, 15.5]
- id: room12
  label: office
  polygon:
  - [35.5, 9.5]
  - [39.5, 9.5]
  - [39.5, 15.5]
  - [35.5, 15.5]
- id: room13
  label: conference room
  polygon:
  - [-0.5, 17.5]
  - [7.5, 17.5]
  - [7.5, 24.5]
  - [-0.5, 24.5]
- id: room14
  label: office
  polygon:
  - [9.5, 17.5]
  - [14.5, 17.5]
  - [14.5, 24.5]
  - [9.5, 24.5]
- id: room15
  label: office
  polygon:
  - [14.5, 17.5]
  - [19.5, 17.5]
  - [19.5, 24.5]
  - [14.5, 24.5]
- id: room16
  label: office
  polygon:
  - [21.5, 17.5]
  - [26.5, 17.5]
  - [26.5, 24.5]
  - [21.5, 24.5]
- id: room17
  label: kitchen
  polygon:
  - [28.5, 17.5]
  - [35.5, 17.5]
  - [35.5, 24.5]
  - [28.5, 24.5]
- id: room18
  label: bathroom
  polygon:
  - [35.5, 17.5]
  - [39.5, 17.5]
  - [39.5, 24.5]
  - [35.5, 24.5]
- id: hall1
  label: hallway
  polygon:
  - [-0.5, 7.5]
  - [39.5, 7.5]
  - [39.5, 9.5]
  - [-0.5, 9.5]
- id: hall2
  label: hallway
  polygon:
  - [-0.5, 15.5]
  - [39.5, 15.5]
  - [39.5, 17.5]
  - [-0.5, 17.5]
- id: hall3
  label: hallway
  polygon:
  - [7.5, 17.5]
  - [9.5, 17.5]
  - [9.5, 24.5]
  - [7.5, 24.5]
- id: hall4
  label: hallway
  polygon:
  - [19.5, -0.5]
  - [21.5, -0.5]
  - [21.5, 7.5]
  - [19.5, 7.5]
- id: hall5
  label: hallway
  polygon:
  - [19.5, 9.5]
  - [21.5, 9.5]
  - [21.5, 15.5]
  - [19.5, 15.5]
- id: hall6
  label: hallway
  polygon:
  - [19.5, 17.5]
  - [21.5, 17.5]
  - [21.5, 24.5]
  - [19.5, 24.5]
- id: hall7
  label: hallway
  polygon:
  - [26.5, -0.5]
  - [28.5, -0.5]
  - [28.5, 7.5]
  - [26.5, 7.5]
- id: hall8
  label: hallway
  polygon:
  - [26.5, 9.5]
  - [28.5, 9.5]
  - [28.5, 15.5]
  - [26.5, 15.5]
- id: hall9
  label: hallway
  polygon:
  - [26.5, 17.5]
  - [28.5, 17.5]
  - [28.5, 24.5]
  - [26.5, 24.5]
places: {grid: 1.0}
