world: office-floor-s7.yaml
directions:
- id: office-floor-s7-d1
  text: walk to the desk, go towards the elevator, go to the trash can, head to the fridge.
  start: {x: 18.0, y: 19.0, theta: 3.141593}
  path: [g7_3, g7_4, g7_5, g7_6, g6_7, g6_6, g6_5, g7_4, g8_3, g9_3, g10_2, g10_1, g11_1, g12_1, g13_1, g14_1, g15_1, g16_0,
    g16_-1, g16_-2, g17_-3, g17_-4, g17_-5, g17_-6, g17_-7, g18_-7, g17_-7, g17_-6, g17_-5, g17_-4, g17_-3, g17_-2, g17_-1,
    g17_0, g18_0, g19_1, g19_2, g20_3, g21_4, g22_5, g23_6, g24_7]
  segments:
  - [0, 4]
  - [4, 20]
  - [20, 25]
  - [25, 41]
  landmarks: [desk10, elevator1, trash_can2, refrigerator1]
- id: office-floor-s7-d2
  text: go straight to the table, go towards the intersection, head to the trash.
  start: {x: 7.0, y: 16.0, theta: 1.570796}
  path: [g-4_0, g-3_1, g-3_2, g-3_3, g-4_3, g-5_4, g-6_5, g-6_6, g-6_7, g-6_8, g-6_7, g-6_6, g-6_5, g-5_4, g-4_3, g-3_3, g-3_2,
    g-3_1, g-3_0, g-3_1, g-3_2, g-3_3, g-3_4]
  segments:
  - [0, 9]
  - [9, 18]
  - [18, 22]
  landmarks: [table3, intersection1, trash_can3]
- id: office-floor-s7-d3
  text: go into the lounge, turn right, turn left.
  start: {x: 19.0, y: 8.0, theta: 3.141593}
  path: [g8_-8, g7_-8, g6_-8, g5_-8, g4_-8, g3_-8, g2_-8, g1_-8, g0_-8, g-1_-8, g-2_-8, g-3_-8, g-4_-8, g-5_-8, g-6_-8, g-7_-8,
    g-7_-9, g-8_-9, g-9_-9, g-10_-9, g-10_-10, g-10_-11, g-10_-12, g-10_-13]
  segments:
  - [0, 16]
  - [16, 19]
  - [19, 23]
  landmarks: [room1, null, null]
- id: office-floor-s7-d4
  text: walk to the desk, go through the door, turn right.
  start: {x: 19.0, y: 5.0, theta: 3.141593}
  path: [g8_-11, g7_-11, g6_-11, g5_-12, g4_-13, g3_-14, g4_-14, g5_-14, g6_-14, g7_-14, g8_-14, g9_-14, g10_-14, g10_-15,
    g10_-16]
  segments:
  - [0, 5]
  - [5, 12]
  - [12, 14]
  landmarks: [desk2, door3, null]
- id: office-floor-s7-d5
  text: walk to the phone, go straight to the trashcan.
  start: {x: 19.0, y: 21.0, theta: 1.570796}
  path: [g8_5, g8_4, g8_3, g9_3, g9_2, g10_1, g11_1, g12_1, g13_1, g14_1, g15_1, g16_1, g16_2, g16_3, g16_4, g16_5]
  segments:
  - [0, 8]
  - [8, 15]
  landmarks: [phone1, trash_can1]
- id: office-floor-s7-d6
  text: turn left, turn left, walk past the trash.
  start: {x: 17.0, y: 14.0, theta: 1.570796}
  path: [g6_-2, g5_-2, g4_-2, g4_-3, g4_-4, g4_-5, g3_-6, g3_-7, g4_-7, g5_-7, g6_-7, g7_-7, g8_-7, g9_-7, g10_-7, g11_-7,
    g12_-7, g13_-7, g14_-7, g15_-7, g16_-7, g17_-7, g18_-7, g19_-7, g20_-7, g21_-7]
  segments:
  - [0, 2]
  - [2, 5]
  - [5, 25]
  landmarks: [null, null, trash_can2]
- id: office-floor-s7-d7
  text: walk to the table.
  start: {x: 6.0, y: 20.0, theta: 0.0}
  path: [g-5_4, g-5_5, g-5_6, g-5_7, g-6_8]
  segments:
  - [0, 4]
  landmarks: [table3]
- id: office-floor-s7-d8
  text: walk towards the elevator, walk towards the refrigerator, walk into the bathroom.
  start: {x: 18.0, y: 24.0, theta: 0.0}
  path: [g7_8, g7_7, g7_6, g7_5, g7_4, g8_3, g9_3, g9_2, g10_1, g11_1, g12_1, g13_1, g14_1, g15_1, g16_0, g16_-1, g16_-2,
    g17_-3, g17_-2, g17_-1, g17_0, g18_0, g19_1, g19_2, g20_3, g21_4, g22_5, g23_6, g24_7, g23_6, g22_5, g21_4, g20_3, g19_2,
    g19_1, g20_1, g21_1, g22_1, g23_1, g24_1, g25_1, g26_1, g26_2]
  segments:
  - [0, 17]
  - [17, 28]
  - [28, 42]
  landmarks: [elevator1, refrigerator1, room18]
- id: office-floor-s7-d9
  text: turn left, go through the door, head to the water fountain.
  start: {x: 16.0, y: 0.0, theta: 1.570796}
  path: [g5_-16, g4_-16, g3_-16, g4_-16, g5_-16, g6_-16, g7_-15, g8_-14, g9_-14, g10_-14, g10_-13, g10_-12, g10_-11, g10_-10,
    g10_-9, g10_-8, g10_-7, g10_-6, g10_-5, g10_-4, g10_-3, g10_-2, g10_-1, g10_0, g10_1, g10_2, g10_3, g10_4, g10_5, g10_6,
    g9_7]
  segments:
  - [0, 2]
  - [2, 9]
  - [9, 30]
  landmarks: [null, door3, water_fountain1]
- id: office-floor-s7-d10
  text: walk to the whiteboard, go towards the stairs.
  start: {x: 28.0, y: 16.0, theta: 3.141593}
  path: [g17_0, g16_0, g15_0, g14_0, g13_0, g12_0, g11_0, g10_0, g10_-1, g9_0, g8_0, g7_0, g6_0, g5_0, g4_0, g3_0, g2_0, g1_0,
    g0_0, g-1_0, g-2_0, g-3_0, g-4_0, g-5_0, g-6_1]
  segments:
  - [0, 8]
  - [8, 24]
  landmarks: [whiteboard1, stairs1]
- id: office-floor-s7-d11
  text: turn right, continue past the sofa.
  start: {x: 4.0, y: 7.0, theta: 3.141593}
  path: [g-7_-9, g-7_-8, g-7_-7, g-7_-8, g-7_-9, g-8_-9, g-9_-9, g-10_-9, g-11_-9]
  segments:
  - [0, 2]
  - [2, 8]
  landmarks: [null, couch2]
- id: office-floor-s7-d12
  text: go through the door near the elevator.
  start: {x: 21.0, y: 14.0, theta: -1.570796}
  path: [g10_-2, g10_-1, g10_0, g11_0, g12_0, g13_0, g14_0, g15_0, g16_0, g16_-1, g16_-2, g16_-3, g17_-4, g18_-4, g19_-4]
  segments:
  - [0, 14]
  landmarks: [door11]
- id: office-floor-s7-d13
  text: turn left, go into the kitchen.
  start: {x: 16.0, y: 21.0, theta: 3.141593}
  path: [g5_5, g5_4, g5_3, g5_2, g6_2, g7_2, g8_3, g9_3, g9_2, g10_1, g11_1, g12_1, g13_1, g14_1, g15_1, g16_1, g17_1, g18_1,
    g19_1, g19_2]
  segments:
  - [0, 3]
  - [3, 19]
  landmarks: [null, room17]
- id: office-floor-s7-d14
  text: walk into the kitchen, walk past the sofa.
  start: {x: 21.0, y: 10.0, theta: 3.141593}
  path: [g10_-6, g10_-5, g10_-4, g10_-3, g10_-2, g10_-1, g10_0, g11_0, g12_0, g13_0, g14_0, g15_0, g16_0, g17_0, g18_0, g19_1,
    g19_2, g19_1, g20_1, g21_1, g22_1, g23_1, g24_1, g25_1]
  segments:
  - [0, 16]
  - [16, 23]
  landmarks: [room17, couch1]
- id: office-floor-s7-d15
  text: go through the door near the microwave, go to the sofa, go to the office, head to the elevator.
  start: {x: 28.0, y: 6.0, theta: 1.570796}
  path: [g17_-10, g17_-9, g17_-8, g17_-7, g17_-6, g17_-5, g17_-4, g17_-3, g17_-2, g17_-1, g17_0, g18_0, g19_1, g19_2, g19_3,
    g19_2, g19_1, g20_1, g21_1, g22_1, g23_1, g24_1, g25_1, g26_1, g27_0, g27_-1, g27_0, g26_0, g25_0, g24_0, g23_0, g22_0,
    g21_0, g20_0, g19_0, g18_0, g17_0, g17_-1, g17_-2, g17_-3]
  segments:
  - [0, 14]
  - [14, 20]
  - [20, 25]
  - [25, 39]
  landmarks: [door17, couch1, room12, elevator1]
- id: office-floor-s7-d16
  text: go straight to the desk, walk into the lounge.
  start: {x: 6.0, y: 4.0, theta: 0.0}
  path: [g-5_-12, g-4_-12, g-3_-12, g-2_-12, g-1_-12, g0_-11, g0_-10, g-1_-9, g-1_-8, g-2_-8, g-3_-8, g-4_-8, g-5_-8, g-6_-8,
    g-7_-8, g-7_-9]
  segments:
  - [0, 5]
  - [5, 15]
  landmarks: [desk1, room1]
- id: office-floor-s7-d17
  text: walk into the lounge, turn right, go through the door.
  start: {x: 20.0, y: 10.0, theta: -1.570796}
  path: [g9_-6, g9_-7, g8_-7, g7_-7, g6_-7, g5_-7, g4_-7, g3_-7, g2_-7, g1_-7, g0_-7, g-1_-7, g-2_-7, g-3_-7, g-4_-7, g-5_-7,
    g-6_-7, g-7_-8, g-7_-9, g-8_-9, g-9_-9, g-10_-9, g-11_-9, g-10_-9, g-9_-9, g-8_-9, g-7_-9, g-7_-8, g-7_-7]
  segments:
  - [0, 18]
  - [18, 22]
  - [22, 28]
  landmarks: [room1, null, door1]
- id: office-floor-s7-d18
  text: go through the door near the elevator, go to the fridge, continue past the seats, continue past the table, go through
    the door.
  start: {x: 39.0, y: 23.0, theta: 1.570796}
  path: [g28_7, g28_6, g28_5, g28_4, g27_3, g26_2, g26_1, g25_1, g24_1, g23_1, g22_1, g21_1, g20_1, g19_1, g18_1, g17_0, g17_-1,
    g17_-2, g17_-3, g17_-4, g18_-4, g19_-4, g18_-4, g17_-4, g17_-3, g17_-2, g17_-1, g17_0, g18_0, g19_1, g19_2, g20_3, g21_4,
    g22_5, g23_6, g24_7, g23_6, g22_5, g21_4, g20_3, g19_2, g19_1, g20_1, g21_1, g22_1, g23_1, g24_1, g25_1, g26_1, g25_1,
    g24_1, g23_1, g22_1, g21_1, g20_1, g19_1, g19_2, g19_3, g19_4, g19_5, g19_4, g19_3, g19_2, g19_1, g19_0]
  segments:
  - [0, 21]
  - [21, 35]
  - [35, 48]
  - [48, 59]
  - [59, 64]
  landmarks: [door11, refrigerator1, couch1, table4, door17]
- id: office-floor-s7-d19
  text: go past the elevator, head to the table.
  start: {x: 34.0, y: 4.0, theta: 1.570796}
  path: [g23_-12, g23_-11, g23_-10, g24_-9, g24_-8, g23_-8, g22_-8, g21_-8, g20_-7, g19_-7, g18_-7, g17_-7, g17_-6, g17_-5,
    g17_-4, g17_-3, g17_-2, g17_-1, g17_0, g18_0, g19_1, g19_2, g19_3]
  segments:
  - [0, 17]
  - [17, 22]
  landmarks: [elevator1, table4]
- id: office-floor-s7-d20
  text: go to the tank, walk to the trash can, go into the office.
  start: {x: 27.0, y: 16.0, theta: 0.0}
  path: [g16_0, g15_0, g14_0, g13_0, g12_0, g11_0, g10_0, g9_0, g8_0, g7_0, g6_0, g5_0, g4_0, g3_0, g2_0, g1_0, g0_0, g-1_0,
    g-2_0, g-3_0, g-4_0, g-5_0, g-6_0, g-5_0, g-4_0, g-3_1, g-3_2, g-3_3, g-3_4, g-3_3, g-3_2, g-2_1, g-1_1, g0_1, g1_1, g2_1,
    g2_2]
  segments:
  - [0, 22]
  - [22, 28]
  - [28, 36]
  landmarks: [tank1, trash_can3, room14]
- id: office-floor-s7-d21
  text: turn right towards the trash.
  start: {x: 38.0, y: 3.0, theta: 3.141593}
  path: [g27_-13, g27_-12, g26_-11, g25_-10, g24_-9, g24_-8, g23_-8, g22_-8, g21_-8, g20_-8, g19_-8, g18_-7]
  segments:
  - [0, 11]
  landmarks: [trash_can2]
- id: office-floor-s7-d22
  text: go through the door, walk towards the couch, walk towards the refrigerator.
  start: {x: 31.0, y: 3.0, theta: 1.570796}
  path: [g20_-13, g19_-12, g18_-11, g17_-11, g16_-11, g16_-10, g16_-9, g16_-8, g16_-7, g16_-6, g16_-5, g16_-4, g16_-3, g16_-2,
    g16_-1, g17_0, g18_0, g19_0, g20_0, g21_0, g22_0, g23_1, g22_1, g21_1, g20_1, g19_1, g19_2, g20_3, g21_4, g22_5, g23_6,
    g24_7]
  segments:
  - [0, 4]
  - [4, 21]
  - [21, 31]
  landmarks: [door5, couch1, refrigerator1]
- id: office-floor-s7-d23
  text: go to the conference room, walk to the desk.
  start: {x: 23.0, y: 5.0, theta: 1.570796}
  path: [g12_-11, g13_-11, g14_-11, g15_-10, g16_-10, g17_-11, g18_-11, g17_-11, g16_-10, g15_-10, g14_-11]
  segments:
  - [0, 6]
  - [6, 10]
  landmarks: [room5, desk3]
- id: office-floor-s7-d24
  text: go through the door, go into the conference room, go into the bathroom.
  start: {x: 14.0, y: 4.0, theta: 1.570796}
  path: [g3_-12, g4_-12, g5_-12, g6_-12, g7_-13, g8_-14, g9_-14, g10_-14, g10_-13, g10_-12, g10_-11, g10_-10, g10_-9, g10_-8,
    g11_-8, g12_-8, g13_-8, g14_-8, g15_-8, g16_-8, g16_-9, g16_-10, g17_-11, g18_-11, g17_-11, g17_-10, g17_-9, g17_-8, g18_-8,
    g19_-8, g20_-8, g21_-8, g22_-8, g23_-8, g24_-8, g24_-9]
  segments:
  - [0, 7]
  - [7, 23]
  - [23, 35]
  landmarks: [door3, room5, room6]
