world: office-floor-s8.yaml
directions:
- id: office-floor-s8-d1
  text: go to the lounge, turn left, turn right towards the couch, walk to the fountain, go through the door.
  start: {x: 34.0, y: 21.0, theta: 0.0}
  path: [g22_11, g22_10, g22_9, g22_8, g21_7, g20_6, g19_5, g19_4, g19_3, g18_2, g17_2, g17_1, g17_0, g18_0, g19_0, g20_0,
    g21_0, g22_-1, g22_-2, g23_-2, g24_-2, g24_-3, g24_-4, g24_-5, g24_-6, g24_-5, g24_-4, g23_-3, g22_-2, g22_-1, g21_0,
    g20_0, g19_0, g18_0, g17_0, g17_1, g17_2, g17_3, g17_4, g17_5, g17_6, g17_7, g17_8, g17_7, g17_6, g17_5, g17_4, g17_3,
    g17_2, g18_2, g19_2]
  segments:
  - [0, 18]
  - [18, 20]
  - [20, 24]
  - [24, 42]
  - [42, 50]
  landmarks: [room5, null, couch1, water_fountain1, door11]
- id: office-floor-s8-d2
  text: head to the phone.
  start: {x: 25.0, y: 21.0, theta: -1.570796}
  path: [g13_11, g13_10, g13_9, g13_8, g13_7, g13_6, g13_5, g13_4, g13_3, g13_2, g14_1, g14_0, g13_0, g12_0, g11_0, g10_0,
    g9_-1, g9_-2, g9_-3, g9_-4, g9_-5, g9_-6, g9_-7, g9_-8, g9_-9]
  segments:
  - [0, 24]
  landmarks: [phone1]
- id: office-floor-s8-d3
  text: go through the door, turn left, turn right.
  start: {x: 25.0, y: 21.0, theta: -1.570796}
  path: [g13_11, g13_10, g13_9, g13_8, g13_7, g13_6, g13_5, g13_4, g13_3, g13_2, g14_1, g14_0, g14_-1, g15_-1, g16_-1, g16_-2,
    g16_-3, g16_-4]
  segments:
  - [0, 12]
  - [12, 14]
  - [14, 17]
  landmarks: [door10, null, null]
- id: office-floor-s8-d4
  text: go through the door, walk past the fountain.
  start: {x: 23.0, y: 2.0, theta: 0.0}
  path: [g11_-8, g12_-8, g13_-8, g14_-8, g15_-8, g16_-8, g17_-8, g17_-7, g17_-6, g17_-5, g17_-4, g17_-3, g17_-2, g17_-1, g17_0,
    g17_1, g17_2, g17_3, g17_4, g17_5, g17_6, g17_7, g17_8, g17_9, g17_10, g17_11]
  segments:
  - [0, 6]
  - [6, 25]
  landmarks: [door4, water_fountain1]
- id: office-floor-s8-d5
  text: go towards the desk, go through the door.
  start: {x: 28.0, y: 12.0, theta: 1.570796}
  path: [g16_2, g17_2, g18_2, g18_3, g18_4, g18_5, g18_6, g19_7, g20_8, g20_9, g20_10, g20_11, g20_10, g20_9, g20_8, g20_7,
    g20_6, g20_5, g19_4, g18_3, g18_2, g17_2, g16_2]
  segments:
  - [0, 11]
  - [11, 22]
  landmarks: [desk5, door11]
- id: office-floor-s8-d6
  text: walk into the conference room, turn right.
  start: {x: 19.0, y: 8.0, theta: 3.141593}
  path: [g7_-2, g6_-2, g5_-2, g4_-2, g3_-2, g2_-2, g1_-2, g0_-3, g-1_-4, g-2_-4, g-2_-3, g-2_-2, g-3_-1, g-4_-1, g-5_-1, g-6_-1,
    g-7_-1, g-8_-1, g-9_-1, g-10_0, g-10_1, g-9_1, g-8_1]
  segments:
  - [0, 20]
  - [20, 22]
  landmarks: [room6, null]
- id: office-floor-s8-d7
  text: go towards the door that is after the staircase, turn left.
  start: {x: 14.0, y: 14.0, theta: 1.570796}
  path: [g2_4, g2_3, g1_2, g0_1, g0_0, g-1_0, g-2_-1, g-2_-2, g-2_-3, g-2_-4, g-1_-4, g0_-4, g1_-4]
  segments:
  - [0, 9]
  - [9, 12]
  landmarks: [door3, null]
- id: office-floor-s8-d8
  text: turn left, go towards the microwave, go through the door, turn left.
  start: {x: 4.0, y: 17.0, theta: 3.141593}
  path: [g-8_7, g-8_6, g-8_5, g-8_4, g-8_3, g-9_2, g-10_1, g-10_0, g-9_-1, g-8_-1, g-7_-1, g-6_-1, g-6_-2, g-6_-3, g-6_-4,
    g-6_-5, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2, g-6_-1, g-6_0, g-7_0, g-8_0, g-9_0, g-10_0]
  segments:
  - [0, 2]
  - [2, 16]
  - [16, 22]
  - [22, 26]
  landmarks: [null, microwave1, door2, null]
- id: office-floor-s8-d9
  text: go towards the trash, go to the phone.
  start: {x: 30.0, y: 16.0, theta: -1.570796}
  path: [g18_6, g18_5, g18_4, g18_3, g18_2, g17_2, g17_1, g16_0, g15_-1, g14_-1, g13_-1, g12_-1, g11_-1, g10_-1, g9_-1, g9_-2,
    g8_-3, g8_-4, g8_-5, g8_-6, g8_-7, g8_-8, g9_-9]
  segments:
  - [0, 19]
  - [19, 22]
  landmarks: [trash_can1, phone1]
- id: office-floor-s8-d10
  text: go through the door.
  start: {x: 24.0, y: 1.0, theta: 1.570796}
  path: [g12_-9, g13_-9, g14_-9, g15_-8, g16_-8, g17_-8]
  segments:
  - [0, 5]
  landmarks: [door4]
- id: office-floor-s8-d11
  text: go into the kitchen, walk to the tank, go towards the cabinets, head to the trashcan, walk to the staircase.
  start: {x: 20.0, y: 16.0, theta: -1.570796}
  path: [g8_6, g8_5, g8_4, g8_3, g8_2, g8_1, g8_0, g7_0, g6_0, g5_0, g4_0, g3_0, g2_0, g1_0, g0_0, g-1_0, g-2_0, g-3_0, g-4_0,
    g-5_0, g-6_-1, g-6_-2, g-6_-1, g-5_-1, g-4_-1, g-3_-1, g-2_-1, g-1_-1, g0_-1, g1_-1, g2_-1, g3_-1, g4_-1, g5_-1, g6_-1,
    g7_-1, g8_0, g8_1, g8_2, g8_3, g8_4, g8_5, g8_6, g9_7, g9_8, g9_9, g8_10, g7_10, g7_9, g7_8, g7_7, g6_6, g6_5, g6_6, g6_7,
    g6_8, g6_9, g7_10, g8_10, g8_9, g8_8, g8_7, g8_6, g8_5, g8_4, g8_3, g8_2, g8_1, g8_0, g8_-1, g8_-2, g8_-3, g8_-4, g8_-5,
    g8_-6, g8_-5, g8_-4, g8_-3, g8_-2, g8_-1, g7_-1, g6_-1, g5_-1, g4_-1, g3_-1, g2_-1, g1_-1, g0_-1, g-1_-1, g-2_-1, g-2_-2]
  segments:
  - [0, 21]
  - [21, 43]
  - [43, 52]
  - [52, 74]
  - [74, 90]
  landmarks: [room2, tank1, cabinet5, trash_can1, stairs1]
- id: office-floor-s8-d12
  text: go past the elevator, go towards the water fountain.
  start: {x: 21.0, y: 18.0, theta: 1.570796}
  path: [g9_8, g9_7, g9_6, g9_5, g9_4, g9_3, g9_2, g9_1, g9_0, g9_-1, g9_-2, g9_-3, g9_-4, g9_-5, g9_-6, g9_-7, g9_-8, g9_-9,
    g9_-10, g9_-9, g9_-8, g9_-7, g9_-6, g9_-5, g9_-4, g9_-3, g9_-2, g9_-1, g10_-1, g11_-1, g12_-1, g13_-1, g14_-1, g15_-1,
    g16_0, g16_1, g16_2, g16_3, g16_4, g16_5, g16_6, g16_7, g17_8]
  segments:
  - [0, 18]
  - [18, 42]
  landmarks: [elevator1, water_fountain1]
- id: office-floor-s8-d13
  text: go through the door, walk to the tank, go towards the elevator, head to the door that is after the tank, continue
    past the trash.
  start: {x: 27.0, y: 6.0, theta: 1.570796}
  path: [g15_-4, g15_-5, g15_-6, g15_-7, g15_-8, g16_-8, g17_-8, g17_-7, g17_-6, g17_-5, g17_-4, g17_-3, g17_-2, g16_-1, g15_0,
    g14_0, g13_0, g12_0, g11_0, g10_0, g9_0, g9_1, g9_2, g9_3, g9_4, g9_5, g9_6, g9_7, g9_6, g9_5, g9_4, g9_3, g9_2, g9_1,
    g9_0, g9_-1, g9_-2, g9_-3, g9_-4, g9_-5, g9_-6, g9_-7, g9_-8, g9_-7, g9_-6, g9_-5, g9_-4, g9_-3, g9_-2, g9_-1, g9_0, g9_1,
    g9_2, g9_3, g9_4, g9_5, g9_6, g9_7, g9_8, g9_9, g8_10, g8_9, g8_8, g8_7, g8_6, g8_5, g8_4, g8_3, g8_2, g8_1, g8_0, g8_-1,
    g8_-2, g8_-3, g8_-4, g8_-5, g8_-6, g8_-7, g8_-8]
  segments:
  - [0, 6]
  - [6, 27]
  - [27, 42]
  - [42, 60]
  - [60, 78]
  landmarks: [door4, tank1, elevator1, door9, trash_can1]
- id: office-floor-s8-d14
  text: walk into the office, walk towards the tank.
  start: {x: 34.0, y: 8.0, theta: 1.570796}
  path: [g22_-2, g22_-1, g21_-1, g20_-1, g19_-1, g18_-1, g17_0, g17_1, g17_2, g18_2, g17_2, g17_1, g16_0, g15_0, g14_0, g13_0,
    g12_0, g11_0, g10_0, g9_0, g9_1, g9_2, g9_3, g9_4, g9_5, g9_6, g9_7]
  segments:
  - [0, 9]
  - [9, 26]
  landmarks: [room11, tank1]
- id: office-floor-s8-d15
  text: turn left to the refrigerator, turn right, go into the copy room.
  start: {x: 6.0, y: 15.0, theta: -1.570796}
  path: [g-6_5, g-5_5, g-4_6, g-3_6, g-3_5, g-3_4, g-3_3, g-3_2, g-3_1, g-3_0, g-4_0, g-5_0, g-6_-1, g-6_-2, g-5_-2, g-5_-3,
    g-5_-4, g-5_-5, g-5_-6, g-5_-5, g-5_-4, g-5_-3, g-6_-2, g-6_-1, g-7_-1, g-8_-1, g-9_-1, g-10_-1, g-11_-1, g-11_-2]
  segments:
  - [0, 14]
  - [14, 18]
  - [18, 29]
  landmarks: [refrigerator1, null, room1]
- id: office-floor-s8-d16
  text: turn right to the table, go through the door, turn left towards the desk, turn right, walk to the water fountain.
  start: {x: 35.0, y: 6.0, theta: -1.570796}
  path: [g23_-4, g22_-4, g21_-4, g20_-4, g21_-3, g22_-2, g22_-1, g22_0, g21_0, g20_0, g19_0, g18_0, g17_0, g17_1, g17_2, g18_2,
    g18_3, g18_4, g18_5, g18_6, g18_7, g18_8, g18_9, g19_10, g20_11, g21_10, g22_9, g23_8, g23_7, g22_6, g21_5, g20_4, g19_3,
    g18_2, g17_2, g17_3, g17_4, g17_5, g17_6, g17_7, g17_8]
  segments:
  - [0, 3]
  - [3, 7]
  - [7, 24]
  - [24, 27]
  - [27, 40]
  landmarks: [table2, door5, desk5, null, water_fountain1]
- id: office-floor-s8-d17
  text: walk towards the whiteboard.
  start: {x: 0.0, y: 14.0, theta: -1.570796}
  path: [g-12_4, g-11_5, g-10_6, g-9_7]
  segments:
  - [0, 3]
  landmarks: [whiteboard3]
- id: office-floor-s8-d18
  text: walk into the bathroom, go past the elevator, walk into the kitchen.
  start: {x: 28.0, y: 15.0, theta: -1.570796}
  path: [g16_5, g16_4, g16_3, g16_2, g16_1, g16_0, g15_0, g14_0, g14_1, g14_0, g13_0, g12_0, g11_0, g10_0, g9_-1, g9_-2, g9_-3,
    g9_-4, g9_-5, g9_-6, g9_-7, g9_-8, g9_-9, g9_-10, g9_-9, g9_-8, g9_-7, g9_-6, g9_-5, g9_-4, g9_-3, g9_-2, g8_-1, g7_-1,
    g6_-1, g5_-1, g4_-1, g3_-1, g2_-1, g1_-1, g0_-1, g-1_-1, g-2_-1, g-3_-1, g-4_-1, g-5_-1, g-6_-1, g-6_-2]
  segments:
  - [0, 8]
  - [8, 23]
  - [23, 47]
  landmarks: [room10, elevator1, room2]
- id: office-floor-s8-d19
  text: go straight towards the copier, head to the refrigerator.
  start: {x: 10.0, y: 16.0, theta: -1.570796}
  path: [g-2_6, g-2_5, g-2_4, g-2_3, g-2_2, g-2_1, g-3_0, g-4_0, g-5_-1, g-6_-1, g-7_-1, g-8_-1, g-9_-1, g-10_-1, g-11_-1,
    g-11_-2, g-12_-3, g-12_-4, g-12_-5, g-12_-6, g-12_-7, g-12_-8, g-12_-9, g-12_-10, g-12_-9, g-12_-8, g-12_-7, g-12_-6,
    g-12_-5, g-12_-4, g-12_-3, g-11_-2, g-11_-1, g-10_-1, g-9_-1, g-8_-1, g-7_-1, g-6_-1, g-6_-2, g-5_-2]
  segments:
  - [0, 23]
  - [23, 39]
  landmarks: [copier1, refrigerator1]
- id: office-floor-s8-d20
  text: go past the fountain, go to the office, turn left, go past the elevator.
  start: {x: 31.0, y: 12.0, theta: 0.0}
  path: [g19_2, g18_2, g17_2, g17_3, g17_4, g17_5, g17_6, g17_7, g17_8, g17_9, g17_10, g17_9, g17_8, g17_7, g17_6, g17_5,
    g17_4, g17_3, g17_2, g18_2, g18_3, g18_4, g18_3, g18_2, g17_2, g17_1, g16_0, g15_0, g14_0, g13_-1, g12_-1, g11_-1, g10_-1,
    g9_-1, g9_-2, g9_-3, g9_-4, g9_-5, g9_-6, g9_-7, g9_-8, g9_-9, g9_-10]
  segments:
  - [0, 10]
  - [10, 19]
  - [19, 21]
  - [21, 42]
  landmarks: [water_fountain1, room11, null, elevator1]
- id: office-floor-s8-d21
  text: go through the door, walk into the bathroom.
  start: {x: 14.0, y: 19.0, theta: 3.141593}
  path: [g2_9, g2_8, g2_7, g2_6, g2_5, g2_4, g2_3, g1_2, g0_1, g0_0, g0_-1, g1_-1, g2_-1, g3_-1, g4_-1, g5_-1, g6_-1, g7_-1,
    g8_-1, g9_-1, g10_-1, g11_-1, g12_-1, g13_-1, g14_0, g14_1]
  segments:
  - [0, 10]
  - [10, 25]
  landmarks: [door8, room10]
- id: office-floor-s8-d22
  text: turn left to the water fountain, go towards the tank.
  start: {x: 24.0, y: 19.0, theta: 3.141593}
  path: [g12_9, g12_8, g12_7, g12_6, g12_5, g12_4, g12_3, g13_2, g14_1, g14_0, g15_0, g16_0, g16_1, g16_2, g16_3, g16_4, g17_5,
    g17_6, g17_7, g17_8, g17_7, g17_6, g17_5, g17_4, g17_3, g17_2, g17_1, g16_0, g15_0, g14_0, g13_0, g12_0, g11_0, g10_0,
    g9_0, g9_1, g9_2, g9_3, g9_4, g9_5, g9_6, g9_7]
  segments:
  - [0, 19]
  - [19, 41]
  landmarks: [water_fountain1, tank1]
- id: office-floor-s8-d23
  text: go through the door, walk towards the desk.
  start: {x: 5.0, y: 11.0, theta: 1.570796}
  path: [g-7_1, g-7_2, g-7_3, g-6_4, g-5_5, g-4_6, g-3_6, g-2_6, g-3_6, g-4_6, g-5_6, g-6_6]
  segments:
  - [0, 7]
  - [7, 11]
  landmarks: [door7, desk2]
- id: office-floor-s8-d24
  text: turn right to the microwave, walk past the table.
  start: {x: 7.0, y: 19.0, theta: 0.0}
  path: [g-5_9, g-5_8, g-5_7, g-4_6, g-3_6, g-3_5, g-3_4, g-3_3, g-3_2, g-3_1, g-3_0, g-4_0, g-5_0, g-6_-1, g-6_-2, g-6_-3,
    g-6_-4, g-6_-5, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2]
  segments:
  - [0, 18]
  - [18, 22]
  landmarks: [microwave1, table1]
