world: office-floor-s0.yaml
directions:
- id: office-floor-s0-d1
  text: go to the couch, head to the door that is after the trash can.
  start: {x: 14.0, y: 1.0, theta: 1.570796}
  path: [g4_-13, g4_-12, g4_-11, g4_-10, g4_-9, g4_-8, g4_-7, g4_-6, g4_-5, g4_-4, g4_-3, g4_-2, g4_-1, g4_0, g5_1, g5_0,
    g5_-1, g5_-2, g5_-3, g5_-4, g5_-5, g5_-6, g5_-7, g5_-8, g6_-8, g7_-8, g8_-8, g9_-8, g10_-8, g11_-8, g12_-9, g13_-9]
  segments:
  - [0, 14]
  - [14, 31]
  landmarks: [couch1, door4]
- id: office-floor-s0-d2
  text: walk into the lab, head to the phone, go to the mailbox, walk towards the stairs, go through the door.
  start: {x: 36.0, y: 7.0, theta: 3.141593}
  path: [g26_-7, g26_-8, g25_-8, g24_-8, g23_-8, g22_-8, g21_-9, g21_-10, g21_-9, g20_-9, g19_-9, g18_-9, g17_-9, g16_-9,
    g15_-9, g14_-9, g13_-9, g12_-9, g11_-9, g10_-9, g9_-9, g8_-9, g7_-9, g6_-9, g5_-9, g4_-9, g3_-9, g2_-9, g1_-9, g0_-9,
    g-1_-9, g-2_-8, g-1_-8, g0_-8, g1_-8, g2_-8, g3_-8, g4_-9, g4_-10, g5_-11, g5_-12, g5_-13, g5_-14, g5_-13, g5_-12, g5_-11,
    g5_-10, g5_-9, g5_-8, g5_-7, g5_-6, g5_-5, g6_-5, g7_-5]
  segments:
  - [0, 7]
  - [7, 31]
  - [31, 42]
  - [42, 50]
  - [50, 53]
  landmarks: [room5, phone1, mailbox1, stairs1, door10]
- id: office-floor-s0-d3
  text: turn left, walk into the kitchen.
  start: {x: 13.0, y: 23.0, theta: 3.141593}
  path: [g3_9, g3_8, g3_7, g3_6, g3_5, g3_4, g3_3, g4_3, g4_2, g4_1, g4_0, g4_-1, g4_-2, g4_-3, g4_-4, g4_-5, g4_-6, g4_-7,
    g4_-8, g4_-9, g4_-10, g5_-11, g6_-11]
  segments:
  - [0, 2]
  - [2, 22]
  landmarks: [null, room3]
- id: office-floor-s0-d4
  text: turn left to the trash, go to the whiteboard, go into the kitchen, continue past the phone.
  start: {x: 21.0, y: 10.0, theta: 0.0}
  path: [g11_-4, g11_-3, g11_-2, g11_-1, g10_-1, g9_-1, g8_-1, g7_-1, g6_-1, g5_-1, g5_-2, g5_-3, g5_-4, g5_-5, g5_-6, g5_-7,
    g5_-8, g6_-8, g7_-8, g8_-8, g9_-8, g10_-8, g11_-8, g12_-9, g13_-9, g14_-9, g15_-9, g16_-9, g17_-9, g18_-9, g19_-9, g20_-9,
    g21_-9, g21_-10, g21_-11, g21_-12, g20_-13, g20_-12, g20_-11, g21_-10, g21_-9, g20_-9, g19_-9, g18_-9, g17_-9, g16_-9,
    g15_-9, g14_-9, g13_-9, g12_-9, g11_-9, g10_-9, g9_-9, g8_-9, g7_-9, g6_-9, g5_-9, g5_-10, g5_-11, g6_-11, g5_-11, g5_-10,
    g4_-9, g3_-9, g2_-9, g1_-9, g0_-9, g-1_-8, g-2_-8, g-3_-8, g-4_-8]
  segments:
  - [0, 23]
  - [23, 36]
  - [36, 59]
  - [59, 70]
  landmarks: [trash_can1, whiteboard2, room3, phone1]
- id: office-floor-s0-d5
  text: go through the door, walk towards the door after the trash, go past the staircase.
  start: {x: 7.0, y: 13.0, theta: 1.570796}
  path: [g-3_-1, g-2_0, g-2_1, g-2_2, g-2_1, g-2_0, g-1_0, g0_0, g1_0, g2_0, g3_0, g4_-1, g4_-2, g4_-3, g4_-4, g4_-5, g4_-6,
    g4_-7, g5_-8, g6_-8, g7_-8, g8_-8, g9_-8, g10_-8, g11_-8, g12_-9, g13_-9, g12_-9, g11_-9, g10_-9, g9_-9, g8_-9, g7_-9,
    g6_-9, g5_-8, g5_-7, g5_-6, g5_-5, g5_-4]
  segments:
  - [0, 3]
  - [3, 26]
  - [26, 38]
  landmarks: [door15, door4, stairs1]
- id: office-floor-s0-d6
  text: turn right, go through the door, turn left to the couch.
  start: {x: 34.0, y: 23.0, theta: 0.0}
  path: [g24_9, g24_8, g24_7, g23_7, g22_6, g21_5, g20_5, g19_5, g19_4, g19_3, g19_2, g19_1, g19_0, g18_0, g17_0, g16_0, g15_0,
    g14_0, g13_0, g12_0, g11_0, g10_0, g9_0, g8_0, g7_0, g6_0, g5_0, g5_1]
  segments:
  - [0, 2]
  - [2, 7]
  - [7, 27]
  landmarks: [null, door19, couch1]
- id: office-floor-s0-d7
  text: go into the office.
  start: {x: 28.0, y: 23.0, theta: -1.570796}
  path: [g18_9, g18_8, g18_7, g19_7, g19_6, g20_5, g21_5]
  segments:
  - [0, 6]
  landmarks: [room19]
- id: office-floor-s0-d8
  text: walk to the elevator, go to the water fountain.
  start: {x: 8.0, y: 15.0, theta: 3.141593}
  path: [g-2_1, g-2_0, g-1_0, g0_0, g1_0, g2_0, g3_0, g4_0, g5_0, g6_0, g7_0, g8_0, g9_0, g10_0, g11_0, g12_0, g13_0, g14_-1,
    g15_-1, g16_-1, g17_-1, g18_-1, g19_0, g19_1, g19_2, g20_3, g20_4, g20_5, g20_6]
  segments:
  - [0, 17]
  - [17, 28]
  landmarks: [elevator1, water_fountain1]
- id: office-floor-s0-d9
  text: go to the desk, turn right, go through the door.
  start: {x: 38.0, y: 9.0, theta: 1.570796}
  path: [g28_-5, g27_-5, g26_-5, g25_-5, g24_-5, g23_-5, g22_-4, g23_-3, g24_-2, g24_-3, g24_-4, g24_-5, g25_-6, g26_-7, g26_-8,
    g26_-9]
  segments:
  - [0, 6]
  - [6, 8]
  - [8, 15]
  landmarks: [desk10, null, door13]
- id: office-floor-s0-d10
  text: head to the intersection.
  start: {x: 32.0, y: 17.0, theta: -1.570796}
  path: [g22_3, g22_4, g21_5, g20_5, g20_4, g20_3, g20_2, g20_1, g19_0, g19_-1]
  segments:
  - [0, 9]
  landmarks: [intersection5]
- id: office-floor-s0-d11
  text: walk to the whiteboard, go towards the table, go through the door, walk towards the mailbox.
  start: {x: 28.0, y: 1.0, theta: -1.570796}
  path: [g18_-13, g17_-13, g16_-13, g15_-12, g14_-11, g13_-10, g13_-9, g14_-9, g15_-9, g16_-9, g17_-9, g18_-9, g19_-9, g20_-9,
    g21_-9, g21_-10, g21_-11, g21_-12, g20_-13, g20_-12, g20_-11, g20_-10, g21_-10, g21_-9, g21_-8, g20_-8, g19_-8, g18_-8,
    g17_-8, g16_-8, g15_-8, g14_-8, g13_-8, g12_-8, g11_-8, g10_-8, g9_-8, g8_-8, g7_-8, g6_-8, g5_-9, g5_-10, g5_-11, g5_-12,
    g5_-13, g5_-14]
  segments:
  - [0, 18]
  - [18, 21]
  - [21, 24]
  - [24, 45]
  landmarks: [whiteboard2, table2, door5, mailbox1]
- id: office-floor-s0-d12
  text: turn left towards the desk, turn right.
  start: {x: 36.0, y: 11.0, theta: 1.570796}
  path: [g26_-3, g25_-3, g24_-3, g23_-3, g22_-4, g21_-3, g20_-2]
  segments:
  - [0, 4]
  - [4, 6]
  landmarks: [desk10, null]
- id: office-floor-s0-d13
  text: go straight to the couch, go to the conference room, walk past the phone.
  start: {x: 9.0, y: 5.0, theta: 0.0}
  path: [g-1_-9, g0_-9, g1_-9, g2_-9, g3_-9, g4_-8, g4_-7, g4_-6, g5_-5, g5_-4, g5_-3, g5_-2, g5_-1, g5_0, g5_1, g5_2, g5_3,
    g5_4, g5_5, g6_5, g5_5, g5_4, g5_3, g5_2, g5_1, g5_0, g5_-1, g5_-2, g5_-3, g5_-4, g5_-5, g5_-6, g5_-7, g4_-8, g3_-8, g2_-8,
    g1_-8, g0_-8, g-1_-8, g-2_-8, g-3_-8, g-4_-8, g-5_-8]
  segments:
  - [0, 14]
  - [14, 19]
  - [19, 42]
  landmarks: [couch1, room17, phone1]
- id: office-floor-s0-d14
  text: walk towards the phone, go to the microwave, go through the door, walk towards the trash can.
  start: {x: 3.0, y: 2.0, theta: 1.570796}
  path: [g-7_-12, g-8_-11, g-9_-10, g-9_-9, g-8_-9, g-7_-9, g-6_-8, g-5_-8, g-4_-8, g-3_-8, g-2_-8, g-1_-8, g0_-8, g1_-8,
    g2_-8, g3_-8, g4_-9, g4_-10, g5_-11, g6_-11, g7_-10, g6_-11, g5_-11, g4_-11, g4_-10, g5_-9, g6_-9, g7_-9, g8_-9, g9_-9,
    g10_-9, g11_-9, g12_-9]
  segments:
  - [0, 10]
  - [10, 20]
  - [20, 23]
  - [23, 32]
  landmarks: [phone1, microwave1, door3, trash_can1]
- id: office-floor-s0-d15
  text: go to the bathroom, go to the office.
  start: {x: 35.0, y: 20.0, theta: 0.0}
  path: [g25_6, g24_6, g23_6, g22_6, g21_5, g20_5, g20_6, g19_7, g18_7, g19_7, g19_6, g20_5, g21_5]
  segments:
  - [0, 8]
  - [8, 12]
  landmarks: [room18, room19]
- id: office-floor-s0-d16
  text: walk into the lab, head to the mailbox, go towards the microwave, go through the door, go to the refrigerator.
  start: {x: 25.0, y: 5.0, theta: 0.0}
  path: [g15_-9, g16_-9, g17_-9, g18_-9, g19_-9, g20_-9, g21_-9, g21_-10, g21_-9, g20_-9, g19_-9, g18_-9, g17_-9, g16_-9,
    g15_-9, g14_-9, g13_-9, g12_-9, g11_-9, g10_-9, g9_-9, g8_-9, g7_-9, g6_-9, g5_-9, g5_-10, g5_-11, g5_-12, g5_-13, g5_-14,
    g5_-13, g5_-12, g5_-11, g6_-11, g7_-10, g6_-11, g5_-11, g4_-11, g5_-11, g6_-11, g7_-11, g8_-11, g9_-11, g10_-11, g11_-10]
  segments:
  - [0, 7]
  - [7, 29]
  - [29, 34]
  - [34, 37]
  - [37, 44]
  landmarks: [room5, mailbox1, microwave1, door3, refrigerator1]
- id: office-floor-s0-d17
  text: go towards the desk, go through the door, turn left towards the couch, go into the bathroom.
  start: {x: 32.0, y: 22.0, theta: 3.141593}
  path: [g22_8, g23_8, g24_8, g25_8, g26_8, g25_8, g24_8, g23_7, g22_6, g21_5, g20_5, g19_5, g19_4, g19_3, g19_2, g19_1, g19_0,
    g18_0, g17_0, g16_0, g15_0, g14_0, g13_0, g12_0, g11_0, g10_0, g9_0, g8_0, g7_0, g6_0, g5_0, g5_1, g5_0, g6_0, g7_0, g8_0,
    g9_0, g10_0, g11_0, g12_0, g13_0, g14_0, g15_0, g16_0, g17_0, g18_0, g19_0, g19_1, g19_2, g19_3, g19_4, g19_5, g19_6,
    g19_7, g18_7]
  segments:
  - [0, 4]
  - [4, 11]
  - [11, 31]
  - [31, 54]
  landmarks: [desk13, door19, couch1, room18]
- id: office-floor-s0-d18
  text: walk towards the desk, go to the refrigerator, go towards the stairs, go towards the phone.
  start: {x: 21.0, y: 15.0, theta: 1.570796}
  path: [g11_1, g10_1, g9_2, g8_3, g7_4, g6_5, g5_5, g5_4, g4_3, g3_3, g2_3, g1_2, g2_2, g3_3, g4_3, g4_2, g4_1, g4_0, g4_-1,
    g4_-2, g4_-3, g4_-4, g4_-5, g4_-6, g4_-7, g4_-8, g4_-9, g4_-10, g5_-11, g6_-11, g7_-11, g8_-11, g9_-11, g10_-11, g11_-10,
    g10_-10, g9_-10, g8_-10, g7_-10, g6_-11, g5_-11, g5_-10, g5_-9, g5_-8, g5_-7, g5_-6, g5_-7, g4_-8, g3_-8, g2_-8, g1_-8,
    g0_-8, g-1_-8, g-2_-8]
  segments:
  - [0, 11]
  - [11, 34]
  - [34, 45]
  - [45, 53]
  landmarks: [desk12, refrigerator1, stairs1, phone1]
- id: office-floor-s0-d19
  text: go through the door, turn left, go towards the fridge.
  start: {x: 11.0, y: 17.0, theta: 1.570796}
  path: [g1_3, g2_3, g3_3, g4_3, g5_3, g5_4, g5_5, g5_6, g5_7, g5_6, g5_5, g5_4, g5_3, g5_2, g5_1, g5_0, g5_-1, g5_-2, g5_-3,
    g5_-4, g5_-5, g5_-6, g5_-7, g5_-8, g5_-9, g5_-10, g5_-11, g6_-11, g7_-11, g8_-11, g9_-11, g10_-11, g11_-10]
  segments:
  - [0, 4]
  - [4, 8]
  - [8, 32]
  landmarks: [door16, null, refrigerator1]
- id: office-floor-s0-d20
  text: go to the stairs, go through the door near the mailbox.
  start: {x: 6.0, y: 16.0, theta: 3.141593}
  path: [g-4_2, g-3_2, g-2_1, g-2_0, g-1_0, g0_0, g1_0, g2_-1, g3_-1, g4_-1, g4_-2, g4_-3, g4_-4, g4_-5, g4_-6, g4_-7, g4_-8,
    g4_-9, g4_-10, g4_-11, g4_-12, g3_-12, g2_-12]
  segments:
  - [0, 7]
  - [7, 22]
  landmarks: [stairs2, door2]
- id: office-floor-s0-d21
  text: go into the kitchen, walk to the mailbox.
  start: {x: 27.0, y: 1.0, theta: 1.570796}
  path: [g17_-13, g16_-13, g15_-12, g14_-11, g13_-10, g13_-9, g12_-9, g11_-9, g10_-9, g9_-9, g8_-9, g7_-9, g6_-9, g5_-9, g5_-10,
    g5_-11, g6_-11, g5_-11, g5_-12, g5_-13, g5_-14]
  segments:
  - [0, 16]
  - [16, 20]
  landmarks: [room3, mailbox1]
- id: office-floor-s0-d22
  text: go into the lounge, walk into the office.
  start: {x: 3.0, y: 14.0, theta: 1.570796}
  path: [g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-2_1, g-2_0, g-3_0, g-4_0, g-5_0, g-6_0, g-7_0, g-7_1]
  segments:
  - [0, 6]
  - [6, 13]
  landmarks: [room15, room14]
- id: office-floor-s0-d23
  text: turn left to the phone, walk towards the mailbox, go to the desk, go through the door.
  start: {x: 24.0, y: 9.0, theta: -1.570796}
  path: [g14_-5, g15_-5, g16_-6, g17_-7, g17_-8, g16_-8, g15_-8, g14_-8, g13_-8, g12_-8, g11_-8, g10_-8, g9_-8, g8_-8, g7_-8,
    g6_-8, g5_-8, g4_-8, g3_-8, g2_-8, g1_-8, g0_-8, g-1_-8, g-2_-8, g-1_-8, g0_-8, g1_-8, g2_-8, g3_-8, g4_-9, g4_-10, g5_-11,
    g5_-12, g5_-13, g5_-14, g5_-13, g4_-12, g3_-12, g2_-12, g1_-12, g0_-13, g1_-13, g2_-13, g3_-12, g4_-12, g5_-12]
  segments:
  - [0, 23]
  - [23, 34]
  - [34, 40]
  - [40, 45]
  landmarks: [phone1, mailbox1, desk2, door2]
- id: office-floor-s0-d24
  text: walk towards the door after the phone, walk to the door that is after the trash, head to the elevator.
  start: {x: 14.0, y: 6.0, theta: -1.570796}
  path: [g4_-8, g3_-8, g2_-8, g1_-8, g0_-8, g-1_-8, g-2_-8, g-3_-8, g-4_-8, g-3_-8, g-2_-8, g-1_-8, g0_-8, g1_-8, g2_-8, g3_-8,
    g4_-8, g5_-8, g6_-8, g7_-8, g8_-8, g9_-8, g10_-8, g11_-8, g12_-9, g13_-9, g12_-9, g11_-9, g10_-9, g9_-9, g8_-9, g7_-9,
    g6_-9, g5_-8, g5_-7, g5_-6, g5_-5, g5_-4, g5_-3, g5_-2, g5_-1, g6_-1, g7_-1, g8_-1, g9_-1, g10_-1, g11_-1, g12_-1, g13_-1,
    g14_-1]
  segments:
  - [0, 8]
  - [8, 25]
  - [25, 49]
  landmarks: [door8, door4, elevator1]
