name: office-floor-s2
robot: {x: 11.0, y: 11.0, theta: 1.570796}
sensor: {range: 5.0, fov_deg: 120.0}
walls:
- - [-0.5, -0.5]
  - [-0.5, 21.5]
- - [-0.5, -0.5]
  - [38.5, -0.5]
- - [-0.5, 10.5]
  - [0.5, 10.5]
- - [-0.5, 12.5]
  - [8.5, 12.5]
- - [-0.5, 21.5]
  - [38.5, 21.5]
- - [1.5, 10.5]
  - [6.5, 10.5]
- - [3.5, -0.5]
  - [3.5, 10.5]
- - [7.5, 10.5]
  - [11.5, 10.5]
- - [8.5, 12.5]
  - [8.5, 19.5]
- - [8.5, 20.5]
  - [8.5, 21.5]
- - [9.5, -0.5]
  - [9.5, 10.5]
- - [10.5, 12.5]
  - [10.5, 21.5]
- - [10.5, 12.5]
  - [15.5, 12.5]
- - [12.5, 10.5]
  - [17.5, 10.5]
- - [14.5, -0.5]
  - [14.5, 10.5]
- - [16.5, 12.5]
  - [22.5, 12.5]
- - [17.5, 12.5]
  - [17.5, 21.5]
- - [18.5, 10.5]
  - [24.5, 10.5]
- - [20.5, -0.5]
  - [20.5, 10.5]
- - [23.5, 12.5]
  - [24.5, 12.5]
- - [24.5, -0.5]
  - [24.5, 5.5]
- - [24.5, 6.5]
  - [24.5, 10.5]
- - [24.5, 12.5]
  - [24.5, 21.5]
- - [26.5, -0.5]
  - [26.5, 10.5]
- - [26.5, 10.5]
  - [30.5, 10.5]
- - [26.5, 12.5]
  - [26.5, 14.5]
- - [26.5, 12.5]
  - [32.5, 12.5]
- - [26.5, 15.5]
  - [26.5, 21.5]
- - [30.5, 12.5]
  - [30.5, 21.5]
- - [31.5, 10.5]
  - [35.5, 10.5]
- - [33.5, -0.5]
  - [33.5, 10.5]
- - [33.5, 12.5]
  - [36.5, 12.5]
- - [34.5, 12.5]
  - [34.5, 21.5]
- - [36.5, 10.5]
  - [38.5, 10.5]
- - [37.5, 12.5]
  - [38.5, 12.5]
- - [38.5, -0.5]
  - [38.5, 21.5]
objects:
- {id: door1, label: door, x: 1.0, y: 10.5}
- {id: door2, label: door, x: 7.0, y: 10.5}
- {id: door3, label: door, x: 12.0, y: 10.5}
- {id: door4, label: door, x: 18.0, y: 10.5}
- {id: door5, label: door, x: 24.5, y: 6.0}
- {id: door6, label: door, x: 31.0, y: 10.5}
- {id: door7, label: door, x: 36.0, y: 10.5}
- {id: door8, label: door, x: 8.5, y: 20.0}
- {id: door9, label: door, x: 16.0, y: 12.5}
- {id: door10, label: door, x: 23.0, y: 12.5}
- {id: door11, label: door, x: 26.5, y: 15.0}
- {id: door12, label: door, x: 33.0, y: 12.5}
- {id: door13, label: door, x: 37.0, y: 12.5}
- {id: intersection1, label: intersection, x: 9.5, y: 11.5}
- {id: intersection2, label: intersection, x: 25.5, y: 11.5}
- {id: intersection3, label: intersection, x: 25.5, y: 11.5}
- {id: water_fountain1, label: water fountain, x: 19.0, y: 10.7}
- {id: water_fountain2, label: water fountain, x: 17.0, y: 12.3}
- {id: trash_can1, label: trash can, x: 30.0, y: 10.7}
- {id: whiteboard1, label: whiteboard, x: 10.3, y: 19.0}
- {id: whiteboard2, label: whiteboard, x: 32.0, y: 10.7}
- {id: mailbox1, label: mailbox, x: 34.0, y: 12.3}
- {id: tank1, label: tank, x: 13.0, y: 12.3}
- {id: phone1, label: phone, x: 24.7, y: 20.0}
- {id: copier1, label: copier, x: 24.7, y: 18.0}
- {id: elevator1, label: elevator, x: 24.7, y: 14.0}
- {id: elevator2, label: elevator, x: -0.3, y: 12.0}
- {id: stairs1, label: stairs, x: 26.3, y: 3.0}
- {id: window1, label: window, x: 35.0, y: 21.3}
- {id: window2, label: window, x: 33.0, y: 21.3}
- {id: copier2, label: copier, x: 1.849, y: 6.816}
- {id: printer1, label: printer, x: 2.891, y: 9.935}
- {id: desk1, label: desk, x: 5.116, y: 7.893}
- {id: cabinet1, label: cabinet, x: 4.803, y: 4.915}
- {id: desk2, label: desk, x: 18.123, y: 7.81}
- {id: cabinet2, label: cabinet, x: 15.074, y: 6.125}
- {id: table1, label: table, x: 21.066, y: 9.047}
- {id: cabinet3, label: cabinet, x: 20.942, y: 6.079}
- {id: whiteboard3, label: whiteboard, x: 21.126, y: 3.801}
- {id: desk3, label: desk, x: 26.86, y: 8.183}
- {id: cabinet4, label: cabinet, x: 33.204, y: 4.028}
- {id: couch1, label: couch, x: 34.765, y: 0.78}
- {id: couch2, label: couch, x: 36.909, y: 3.229}
- {id: table2, label: table, x: 37.016, y: 6.909}
- {id: table3, label: table, x: 2.151, y: 19.2}
- {id: whiteboard4, label: whiteboard, x: 5.19, y: 20.776}
- {id: table4, label: table, x: 11.851, y: 17.214}
- {id: whiteboard5, label: whiteboard, x: 11.919, y: 20.224}
- {id: table5, label: table, x: 30.135, y: 14.009}
- {id: cabinet5, label: cabinet, x: 29.87, y: 16.917}
- {id: whiteboard6, label: whiteboard, x: 28.194, y: 16.863}
- {id: refrigerator1, label: refrigerator, x: 32.202, y: 16.073}
- {id: microwave1, label: microwave, x: 31.202, y: 19.158}
- {id: table6, label: table, x: 34.052, y: 15.087}
- {id: desk4, label: desk, x: 35.759, y: 12.999}
- {id: cabinet6, label: cabinet, x: 38.004, y: 12.921}
regions:
- id: room1
  label: copy room
  polygon:
  - [-0.5, -0.5]
  - [3.5, -0.5]
  - [3.5, 10.5]
  - [-0.5, 10.5]
- id: room2
  label: office
  polygon:
  - [3.5, -0.5]
  - [9.5, -0.5]
  - [9.5, 10.5]
  - [3.5, 10.5]
- id: room3
  label: bathroom
  polygon:
  - [9.5, -0.5]
  - [14.5, -0.5]
  - [14.5, 10.5]
  - [9.5, 10.5]
- id: room4
  label: office
  polygon:
  - [14.5, -0.5]
  - [20.5, -0.5]
  - [20.5, 10.5]
  - [14.5, 10.5]
- id: room5
  label: lab
  polygon:
  - [20.5, -0.5]
  - [24.5, -0.5]
  - [24.5, 10.5]
  - [20.5, 10.5]
- id: room6
  label: office
  polygon:
  - [26.5, -0.5]
  - [33.5, -0.5]
  - [33.5, 10.5]
  - [26.5, 10.5]
- id: room7
  label: lounge
  polygon:
  - [33.5, -0.5]
  - [38.5, -0.5]
  - [38.5, 10.5]
  - [33.5, 10.5]
- id: room8
  label: conference room
  polygon:
  - [-0.5, 12.5]
  - [8.5, 12.5]
  - [8.5, 21.5]
  - [-0.5, 21.5]
- id: room9
  label: conference room
  polygon:
  - [10.5, 12.5]
  - [17.5, 12.5]
  - [17.5, 21.5]
  - [10.5, 21.5]
- id: room10
  label: bathroom
  polygon:
  - [17.5, 12.5]
  - [24.5, 12.5]
  - [24.5, 21.5]
  - [17.5, 21.5]
- id: room11
  label: lab
  polygon:
  - [26.5, 12.5]
  - [30.5, 12.5]
  - [30.5, 21.5]
  - [26.5, 21.5]
- id: room12
  label: kitchen
  polygon:
  - [30.5, 12.5]
  - [34.5, 12.5]
  - [34.5, 21.5]
  - [30.5, 21.5]
- id: room13
  label: office
  polygon:
  - [34.5, 12.5]
  - [38.5, 12.5]
  - [38.5, 21.5]
  - [34.5, 21.5]
- id: hall1
  label: hallway
  polygon:
  - [-0.5, 10.5]
  - [38.5, 10.5]
  - [38.5, 12.5]
  - [-0.5, 12.5]
- id: hall2
  label: hallway
  polygon:
  - [8.5, 12.5]
  - [10.5, 12.5]
  - [10.5, 21.5]
  - [8.5, 21.5]
- id: hall3
  label: hallway
  polygon:
  - [24.5, -0.5]
  - [26.5, -0.5]
  - [26.5, 10.5]
  - [24.5, 10.5]
- id: hall4
  label: hallway
  polygon:
  - [24.5, 12.5]
  - [26.5, 12.5]
  - [26.5, 21.5]
  - [24.5, 21.5]
places: {grid: 1.0}
