name: office-floor-s5
robot: {x: 33.0, y: 14.0, theta: 3.141593}
sensor: {range: 5.0, fov_deg: 120.0}
walls:
- - [-0.5, -0.5]
  - [-0.5, 26.5]
- - [-0.5, -0.5]
  - [36.5, -0.5]
- - [-0.5, 12.5]
  - [6.5, 12.5]
- - [-0.5, 14.5]
  - [6.5, 14.5]
- - [-0.5, 26.5]
  - [36.5, 26.5]
- - [6.5, -0.5]
  - [6.5, 1.5]
- - [6.5, 2.5]
  - [6.5, 12.5]
- - [6.5, 14.5]
  - [6.5, 20.5]
- - [6.5, 21.5]
  - [6.5, 26.5]
- - [8.5, -0.5]
  - [8.5, 12.5]
- - [8.5, 12.5]
  - [14.5, 12.5]
- - [8.5, 14.5]
  - [8.5, 18.5]
- - [8.5, 14.5]
  - [16.5, 14.5]
- - [8.5, 19.5]
  - [8.5, 26.5]
- - [14.5, -0.5]
  - [14.5, 10.5]
- - [14.5, 11.5]
  - [14.5, 12.5]
- - [14.5, 14.5]
  - [14.5, 26.5]
- - [16.5, -0.5]
  - [16.5, 8.5]
- - [16.5, 9.5]
  - [16.5, 12.5]
- - [16.5, 12.5]
  - [25.5, 12.5]
- - [17.5, 14.5]
  - [23.5, 14.5]
- - [18.5, 14.5]
  - [18.5, 26.5]
- - [20.5, -0.5]
  - [20.5, 12.5]
- - [24.5, 14.5]
  - [25.5, 14.5]
- - [25.5, -0.5]
  - [25.5, 8.5]
- - [25.5, 9.5]
  - [25.5, 12.5]
- - [25.5, 14.5]
  - [25.5, 26.5]
- - [27.5, -0.5]
  - [27.5, 6.5]
- - [27.5, 7.5]
  - [27.5, 12.5]
- - [27.5, 12.5]
  - [33.5, 12.5]
- - [27.5, 14.5]
  - [27.5, 26.5]
- - [27.5, 14.5]
  - [30.5, 14.5]
- - [31.5, -0.5]
  - [31.5, 12.5]
- - [31.5, 14.5]
  - [33.5, 14.5]
- - [32.5, 14.5]
  - [32.5, 26.5]
- - [34.5, 12.5]
  - [36.5, 12.5]
- - [34.5, 14.5]
  - [36.5, 14.5]
- - [36.5, -0.5]
  - [36.5, 26.5]
objects:
- {id: door1, label: door, x: 6.5, y: 2.0}
- {id: door2, label: door, x: 14.5, y: 11.0}
- {id: door3, label: door, x: 16.5, y: 9.0}
- {id: door4, label: door, x: 25.5, y: 9.0}
- {id: door5, label: door, x: 27.5, y: 7.0}
- {id: door6, label: door, x: 34.0, y: 12.5}
- {id: door7, label: door, x: 6.5, y: 21.0}
- {id: door8, label: door, x: 8.5, y: 19.0}
- {id: door9, label: door, x: 17.0, y: 14.5}
- {id: door10, label: door, x: 24.0, y: 14.5}
- {id: door11, label: door, x: 31.0, y: 14.5}
- {id: door12, label: door, x: 34.0, y: 14.5}
- {id: intersection1, label: intersection, x: 7.5, y: 13.5}
- {id: intersection2, label: intersection, x: 7.5, y: 13.5}
- {id: intersection3, label: intersection, x: 15.5, y: 13.5}
- {id: intersection4, label: intersection, x: 26.5, y: 13.5}
- {id: intersection5, label: intersection, x: 26.5, y: 13.5}
- {id: water_fountain1, label: water fountain, x: 27.0, y: -0.3}
- {id: water_fountain2, label: water fountain, x: 8.3, y: 5.0}
- {id: trash_can1, label: trash can, x: 8.3, y: 21.0}
- {id: trash_can2, label: trash can, x: 16.3, y: 4.0}
- {id: trash_can3, label: trash can, x: 25.7, y: 20.0}
- {id: whiteboard1, label: whiteboard, x: 6.7, y: 5.0}
- {id: tank1, label: tank, x: 21.0, y: 12.7}
- {id: phone1, label: phone, x: 27.3, y: 2.0}
- {id: copier1, label: copier, x: 25.7, y: 23.0}
- {id: elevator1, label: elevator, x: 27.3, y: 26.0}
- {id: elevator2, label: elevator, x: 36.3, y: 13.0}
- {id: stairs1, label: stairs, x: 25.0, y: 12.7}
- {id: window1, label: window, x: 22.0, y: -0.3}
- {id: window2, label: window, x: -0.3, y: 8.0}
- {id: desk1, label: desk, x: 0.139, y: 7.043}
- {id: cabinet1, label: cabinet, x: 6.215, y: 0.919}
- {id: desk2, label: desk, x: 9.203, y: 3.185}
- {id: cabinet2, label: cabinet, x: 13.77, y: 3.816}
- {id: table1, label: table, x: 20.232, y: 10.01}
- {id: cabinet3, label: cabinet, x: 20.028, y: 8.786}
- {id: whiteboard2, label: whiteboard, x: 17.089, y: 0.023}
- {id: table2, label: table, x: 30.804, y: 10.158}
- {id: whiteboard3, label: whiteboard, x: 30.999, y: 4.099}
- {id: refrigerator1, label: refrigerator, x: 36.084, y: 1.026}
- {id: microwave1, label: microwave, x: 35.921, y: 7.991}
- {id: table3, label: table, x: 31.857, y: 7.997}
- {id: desk3, label: desk, x: 2.843, y: 17.836}
- {id: cabinet4, label: cabinet, x: 4.769, y: 26.078}
- {id: desk4, label: desk, x: 12.128, y: 22.043}
- {id: cabinet5, label: cabinet, x: 9.063, y: 17.037}
- {id: couch1, label: couch, x: 17.058, y: 21.983}
- {id: couch2, label: couch, x: 15.828, y: 20.886}
- {id: table4, label: table, x: 17.837, y: 22.855}
- {id: table5, label: table, x: 22.974, y: 16.874}
- {id: whiteboard4, label: whiteboard, x: 24.094, y: 22.99}
- {id: desk5, label: desk, x: 30.094, y: 21.003}
- {id: cabinet6, label: cabinet, x: 29.846, y: 16.791}
- {id: table6, label: table, x: 33.82, y: 25.229}
- {id: cabinet7, label: cabinet, x: 36.155, y: 19.14}
- {id: whiteboard5, label: whiteboard, x: 35.068, y: 19.982}
regions:
- id: room1
  label: office
  polygon:
  - [-0.5, -0.5]
  - [6.5, -0.5]
  - [6.5, 12.5]
  - [-0.5, 12.5]
- id: room2
  label: office
  polygon:
  - [8.5, -0.5]
  - [14.5, -0.5]
  - [14.5, 12.5]
  - [8.5, 12.5]
- id: room3
  label: lab
  polygon:
  - [16.5, -0.5]
  - [20.5, -0.5]
  - [20.5, 12.5]
  - [16.5, 12.5]
- id: room4
  label: bathroom
  polygon:
  - [20.5, -0.5]
  - [25.5, -0.5]
  - [25.5, 12.5]
  - [20.5, 12.5]
- id: room5
  label: conference room
  polygon:
  - [27.5, -0.5]
  - [31.5, -0.5]
  - [31.5, 12.5]
  - [27.5, 12.5]
- id: room6
  label: kitchen
  polygon:
  - [31.5, -0.5]
  - [36.5, -0.5]
  - [36.5, 12.5]
  - [31.5, 12.5]
- id: room7
  label: office
  polygon:
  - [-0.5, 14.5]
  - [6.5, 14.5]
  - [6.5, 26.5]
  - [-0.5, 26.5]
- id: room8
  label: office
  polygon:
  - [8.5, 14.5]
  - [14.5, 14.5]
  - [14.5, 26.5]
  - [8.5, 26.5]
- id: room9
  label: lounge
  polygon:
  - [14.5, 14.5]
  - [18.5, 14.5]
  - [18.5, 26.5]
  - [14.5, 26.5]
- id: room10
  label: conference room
  polygon:
  - [18.5, 14.5]
  - [25.5, 14.5]
  - [25.5, 26.5]
  - [18.5, 26.5]
- id: room11
  label: office
  polygon:
  - [27.5, 14.5]
  - [32.5, 14.5]
  - [32.5, 26.5]
  - [27.5, 26.5]
- id: room12
  label: lab
  polygon:
  - [32.5, 14.5]
  - [36.5, 14.5]
  - [36.5, 26.5]
  - [32.5, 26.5]
- id: hall1
  label: hallway
  polygon:
  - [-0.5, 12.5]
  - [36.5, 12.5]
  - [36.5, 14.5]
  - [-0.5, 14.5]
- id: hall2
  label: hallway
  polygon:
  - [6.5, -0.5]
  - [8.5, -0.5]
  - [8.5, 12.5]
  - [6.5, 12.5]
- id: hall3
  label: hallway
  polygon:
  - [6.5, 14.5]
  - [8.5, 14.5]
  - [8.5, 26.5]
  - [6.5, 26.5]
- id: hall4
  label: hallway
  polygon:
  - [14.5, -0.5]
  - [16.5, -0.5]
  - [16.5, 12.5]
  - [14.5, 12.5]
- id: hall5
  label: hallway
  polygon:
  - [25.5, -0.5]
  - [27.5, -0.5]
  - [27.5, 12.5]
  - [25.5, 12.5]
- id: hall6
  label: hallway
  polygon:
  - [25.5, 14.5]
  - [27.5, 14.5]
  - [27.5, 26.5]
  - [25.5, 26.5]
places: {grid: 1.0}
