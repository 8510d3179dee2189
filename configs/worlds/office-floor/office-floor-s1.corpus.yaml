world: office-floor-s1.yaml
directions:
- id: office-floor-s1-d1
  text: walk towards the whiteboard, go to the kitchen, go towards the fountain, head to the phone, go to the conference room.
  start: {x: 1.0, y: 11.0, theta: 3.141593}
  path: [g-25_-6, g-24_-6, g-23_-7, g-22_-8, g-21_-9, g-21_-10, g-20_-10, g-19_-10, g-19_-9, g-19_-8, g-19_-7, g-19_-6, g-19_-5,
    g-19_-4, g-19_-3, g-19_-2, g-19_-3, g-19_-4, g-19_-5, g-19_-6, g-19_-7, g-19_-8, g-19_-9, g-18_-10, g-17_-10, g-16_-10,
    g-15_-11, g-15_-12, g-15_-11, g-14_-11, g-13_-11, g-12_-11, g-11_-11, g-10_-10, g-10_-9, g-10_-8, g-10_-9, g-9_-10, g-8_-10,
    g-7_-10, g-6_-10, g-5_-10, g-4_-11, g-3_-11, g-2_-11, g-1_-11, g0_-11, g1_-10, g1_-9, g1_-8, g2_-7, g2_-6, g3_-6]
  segments:
  - [0, 15]
  - [15, 27]
  - [27, 35]
  - [35, 42]
  - [42, 52]
  landmarks: [whiteboard2, room2, water_fountain2, phone1, room10]
- id: office-floor-s1-d2
  text: go through the door, continue past the whiteboard, walk past the elevator, go into the lounge, go past the phone.
  start: {x: 7.0, y: 19.0, theta: 1.570796}
  path: [g-19_2, g-19_1, g-20_1, g-21_1, g-21_2, g-21_3, g-21_2, g-21_1, g-20_1, g-19_0, g-19_-1, g-19_-2, g-19_-3, g-19_-4,
    g-19_-3, g-19_-2, g-19_-1, g-18_0, g-17_0, g-16_0, g-15_0, g-14_0, g-13_0, g-12_0, g-11_0, g-10_0, g-10_-1, g-10_-2, g-10_-3,
    g-10_-4, g-10_-5, g-10_-6, g-10_-7, g-10_-8, g-10_-9, g-9_-10, g-8_-10, g-7_-10, g-6_-10, g-5_-10, g-4_-10, g-3_-10, g-2_-10,
    g-1_-10, g0_-10, g1_-11, g1_-12, g1_-11, g0_-11, g-1_-11, g-2_-11, g-3_-11, g-4_-11, g-5_-11, g-6_-11]
  segments:
  - [0, 5]
  - [5, 13]
  - [13, 25]
  - [25, 46]
  - [46, 54]
  landmarks: [door11, whiteboard2, elevator2, room5, phone1]
- id: office-floor-s1-d3
  text: go into the kitchen, go past the whiteboard, go to the bathroom, walk into the lounge.
  start: {x: 1.0, y: 16.0, theta: 3.141593}
  path: [g-25_-1, g-25_-2, g-25_-3, g-25_-4, g-24_-5, g-23_-6, g-22_-7, g-22_-8, g-21_-9, g-21_-10, g-20_-10, g-19_-10, g-18_-10,
    g-17_-10, g-16_-10, g-15_-11, g-15_-12, g-15_-11, g-16_-11, g-17_-11, g-18_-10, g-18_-9, g-18_-8, g-18_-7, g-19_-6, g-19_-5,
    g-19_-4, g-19_-3, g-19_-2, g-19_-1, g-19_0, g-19_1, g-18_1, g-17_1, g-16_1, g-15_1, g-14_1, g-13_1, g-12_1, g-11_1, g-10_1,
    g-9_1, g-8_1, g-7_1, g-6_1, g-5_1, g-5_2, g-5_1, g-4_1, g-3_1, g-2_1, g-1_1, g0_1, g1_0, g1_-1, g1_-2, g1_-3, g1_-4, g1_-5,
    g1_-6, g1_-7, g1_-8, g1_-9, g1_-10, g1_-11, g1_-12]
  segments:
  - [0, 16]
  - [16, 31]
  - [31, 46]
  - [46, 65]
  landmarks: [room2, whiteboard2, room13, room5]
- id: office-floor-s1-d4
  text: go towards the door after the phone, walk towards the door that is after the mailbox.
  start: {x: 10.0, y: 8.0, theta: 1.570796}
  path: [g-16_-9, g-16_-8, g-16_-7, g-15_-6, g-14_-5, g-13_-4, g-12_-3, g-11_-2, g-10_-2, g-10_-3, g-10_-4, g-10_-5, g-10_-6,
    g-10_-7, g-10_-8, g-10_-9, g-9_-10, g-8_-10, g-7_-10, g-6_-10, g-5_-10, g-4_-11, g-3_-11, g-2_-11, g-1_-11, g0_-11, g1_-10,
    g1_-9, g1_-8, g1_-7, g1_-6, g1_-5, g1_-4, g1_-3, g1_-2, g1_-1, g1_0, g0_1, g-1_1, g-2_1, g-3_1, g-4_1, g-5_1]
  segments:
  - [0, 22]
  - [22, 42]
  landmarks: [door4, door13]
- id: office-floor-s1-d5
  text: walk towards the table, go towards the trash can, walk to the desk.
  start: {x: 1.0, y: 2.0, theta: -1.570796}
  path: [g-25_-15, g-25_-14, g-25_-13, g-24_-12, g-24_-11, g-23_-11, g-22_-11, g-21_-11, g-20_-11, g-19_-11, g-18_-11, g-17_-11,
    g-16_-11, g-15_-11, g-15_-12, g-15_-13, g-15_-14, g-15_-15, g-15_-16, g-14_-17, g-14_-16, g-14_-15, g-14_-14, g-14_-13,
    g-15_-12, g-15_-11, g-14_-11, g-13_-11, g-12_-11, g-11_-11, g-10_-11, g-9_-11, g-8_-11, g-7_-11, g-6_-11, g-5_-11, g-4_-11,
    g-3_-11, g-2_-10, g-3_-11, g-3_-12, g-2_-12, g-1_-12]
  segments:
  - [0, 19]
  - [19, 38]
  - [38, 42]
  landmarks: [table1, trash_can1, desk3]
- id: office-floor-s1-d6
  text: head to the phone, walk to the refrigerator, turn right.
  start: {x: 26.0, y: 12.0, theta: 1.570796}
  path: [g0_-5, g-1_-5, g-2_-5, g-3_-5, g-4_-4, g-5_-3, g-6_-2, g-7_-2, g-8_-2, g-9_-2, g-9_-3, g-9_-4, g-9_-5, g-9_-6, g-9_-7,
    g-9_-8, g-9_-9, g-9_-10, g-8_-10, g-7_-10, g-6_-10, g-5_-10, g-4_-11, g-5_-11, g-6_-11, g-7_-11, g-8_-11, g-9_-11, g-10_-11,
    g-11_-11, g-12_-11, g-13_-11, g-14_-11, g-15_-11, g-15_-12, g-15_-13, g-15_-14, g-15_-15, g-16_-15, g-17_-15]
  segments:
  - [0, 22]
  - [22, 37]
  - [37, 39]
  landmarks: [phone1, refrigerator1, null]
- id: office-floor-s1-d7
  text: walk past the fountain, go into the conference room, walk towards the elevator.
  start: {x: 16.0, y: 20.0, theta: -1.570796}
  path: [g-10_3, g-10_2, g-10_1, g-10_0, g-10_-1, g-10_-2, g-10_-3, g-10_-4, g-10_-5, g-10_-6, g-10_-7, g-10_-8, g-10_-9,
    g-10_-10, g-10_-11, g-9_-11, g-8_-11, g-7_-11, g-6_-11, g-5_-11, g-4_-11, g-3_-11, g-2_-11, g-1_-11, g0_-11, g1_-10, g1_-9,
    g1_-8, g1_-7, g2_-6, g3_-6, g2_-6, g2_-5, g2_-4, g2_-3, g2_-2, g2_-1, g1_0, g0_0]
  segments:
  - [0, 14]
  - [14, 30]
  - [30, 38]
  landmarks: [water_fountain2, room10, elevator1]
- id: office-floor-s1-d8
  text: walk to the table, go through the door, walk to the trashcan.
  start: {x: 7.0, y: 16.0, theta: -1.570796}
  path: [g-19_-1, g-19_-2, g-19_-3, g-19_-4, g-19_-5, g-19_-6, g-19_-7, g-19_-8, g-19_-9, g-18_-10, g-17_-10, g-16_-10, g-15_-11,
    g-15_-12, g-15_-13, g-15_-14, g-15_-15, g-15_-16, g-14_-17, g-14_-16, g-14_-15, g-14_-14, g-14_-13, g-15_-12, g-15_-11,
    g-15_-10, g-14_-10, g-13_-10, g-12_-10, g-11_-10, g-10_-10, g-9_-10, g-8_-10, g-7_-10, g-6_-10, g-5_-10, g-4_-10, g-3_-10,
    g-2_-10]
  segments:
  - [0, 18]
  - [18, 25]
  - [25, 38]
  landmarks: [table1, door2, trash_can1]
- id: office-floor-s1-d9
  text: head to the mailbox.
  start: {x: 22.0, y: 16.0, theta: 3.141593}
  path: [g-4_-1, g-5_-1, g-6_-1, g-7_-1, g-8_-2, g-9_-2, g-9_-1, g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0,
    g0_1]
  segments:
  - [0, 16]
  landmarks: [mailbox1]
- id: office-floor-s1-d10
  text: walk into the lounge, walk to the microwave.
  start: {x: 10.0, y: 4.0, theta: 1.570796}
  path: [g-16_-13, g-15_-12, g-15_-11, g-14_-11, g-13_-11, g-12_-11, g-11_-11, g-10_-11, g-9_-11, g-8_-11, g-7_-11, g-6_-11,
    g-5_-11, g-4_-11, g-3_-11, g-2_-11, g-1_-11, g0_-11, g1_-11, g1_-12, g1_-11, g0_-11, g-1_-11, g-2_-11, g-3_-11, g-4_-11,
    g-5_-11, g-6_-11, g-7_-11, g-8_-11, g-9_-11, g-10_-11, g-11_-11, g-12_-11, g-13_-11, g-14_-11, g-15_-11, g-15_-12, g-15_-13,
    g-15_-14, g-16_-15]
  segments:
  - [0, 19]
  - [19, 40]
  landmarks: [room5, microwave1]
- id: office-floor-s1-d11
  text: walk towards the phone, walk towards the refrigerator, go through the door, walk to the whiteboard.
  start: {x: 12.0, y: 9.0, theta: -1.570796}
  path: [g-14_-8, g-14_-7, g-14_-6, g-14_-5, g-13_-4, g-12_-3, g-11_-2, g-10_-2, g-10_-3, g-10_-4, g-10_-5, g-10_-6, g-10_-7,
    g-10_-8, g-10_-9, g-9_-10, g-8_-10, g-7_-10, g-6_-10, g-5_-10, g-4_-11, g-5_-11, g-6_-11, g-7_-11, g-8_-11, g-9_-11, g-10_-11,
    g-11_-11, g-12_-11, g-13_-11, g-14_-11, g-15_-11, g-15_-12, g-15_-13, g-15_-14, g-15_-15, g-15_-14, g-15_-13, g-15_-12,
    g-15_-11, g-15_-10, g-16_-10, g-17_-10, g-18_-10, g-18_-9, g-18_-8, g-18_-7, g-18_-6, g-18_-5, g-18_-4, g-18_-3, g-19_-2]
  segments:
  - [0, 20]
  - [20, 35]
  - [35, 40]
  - [40, 51]
  landmarks: [phone1, refrigerator1, door2, whiteboard2]
- id: office-floor-s1-d12
  text: go through the door, walk to the door after the trash can.
  start: {x: 13.0, y: 2.0, theta: -1.570796}
  path: [g-13_-15, g-13_-14, g-14_-13, g-15_-12, g-15_-11, g-15_-10, g-14_-10, g-13_-10, g-12_-10, g-11_-10, g-10_-10, g-9_-10,
    g-8_-10, g-7_-10, g-6_-10, g-5_-10, g-4_-10, g-3_-10, g-2_-10, g-1_-10, g0_-10, g1_-11]
  segments:
  - [0, 5]
  - [5, 21]
  landmarks: [door2, door5]
- id: office-floor-s1-d13
  text: head to the stairs, walk to the trashcan.
  start: {x: 19.0, y: 12.0, theta: -1.570796}
  path: [g-7_-5, g-7_-4, g-7_-3, g-8_-2, g-9_-2, g-9_-1, g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0, g0_0,
    g1_1, g1_2, g1_3, g1_4, g1_5, g1_6, g1_5, g1_4, g1_3, g1_2, g1_1, g1_0, g1_-1, g1_-2, g1_-3, g1_-4, g1_-5, g1_-6, g1_-7,
    g1_-8, g1_-9, g1_-10, g0_-10, g-1_-10, g-2_-10]
  segments:
  - [0, 21]
  - [21, 40]
  landmarks: [stairs1, trash_can1]
- id: office-floor-s1-d14
  text: turn left, turn right, walk past the trash, go into the conference room.
  start: {x: 34.0, y: 23.0, theta: 3.141593}
  path: [g8_6, g8_5, g8_4, g7_4, g6_4, g5_4, g4_4, g3_5, g2_5, g2_4, g2_3, g2_2, g2_1, g2_0, g2_-1, g2_-2, g2_-3, g2_-4, g2_-5,
    g2_-6, g2_-7, g2_-8, g2_-9, g1_-10, g0_-10, g-1_-10, g-2_-10, g-3_-10, g-4_-10, g-3_-10, g-2_-10, g-1_-10, g0_-10, g1_-10,
    g1_-9, g1_-8, g1_-7, g2_-6, g3_-6]
  segments:
  - [0, 2]
  - [2, 5]
  - [5, 28]
  - [28, 38]
  landmarks: [null, null, trash_can1, room10]
- id: office-floor-s1-d15
  text: go towards the table, walk to the door that is after the mailbox, turn right.
  start: {x: 21.0, y: 4.0, theta: 1.570796}
  path: [g-5_-13, g-4_-13, g-3_-12, g-3_-11, g-2_-11, g-1_-11, g0_-11, g1_-11, g1_-12, g2_-12, g3_-13, g2_-13, g1_-12, g1_-11,
    g1_-10, g1_-9, g1_-8, g1_-7, g1_-6, g1_-5, g1_-4, g1_-3, g1_-2, g1_-1, g1_0, g0_1, g-1_1, g-2_1, g-3_1, g-4_1, g-5_1,
    g-5_2, g-5_3, g-5_4]
  segments:
  - [0, 10]
  - [10, 30]
  - [30, 33]
  landmarks: [table2, door13, null]
- id: office-floor-s1-d16
  text: go through the door, head to the desk, walk to the door that is after the trashcan.
  start: {x: 15.0, y: 4.0, theta: -1.570796}
  path: [g-11_-13, g-11_-12, g-11_-11, g-11_-10, g-11_-11, g-11_-12, g-11_-13, g-11_-14, g-10_-15, g-10_-14, g-10_-13, g-11_-12,
    g-11_-11, g-10_-11, g-9_-11, g-8_-11, g-7_-10, g-6_-10, g-5_-10, g-4_-10, g-3_-10, g-2_-10, g-1_-10, g0_-10, g1_-11]
  segments:
  - [0, 3]
  - [3, 8]
  - [8, 24]
  landmarks: [door3, desk2, door5]
- id: office-floor-s1-d17
  text: go to the trash, go to the desk, go to the refrigerator, turn right, go towards the table.
  start: {x: 19.0, y: 12.0, theta: 3.141593}
  path: [g-7_-5, g-7_-4, g-7_-3, g-8_-2, g-9_-2, g-9_-3, g-9_-4, g-9_-5, g-9_-6, g-9_-7, g-9_-8, g-9_-9, g-9_-10, g-8_-10,
    g-7_-10, g-6_-10, g-5_-10, g-4_-10, g-3_-10, g-2_-10, g-3_-11, g-3_-12, g-2_-12, g-1_-12, g-2_-12, g-3_-12, g-3_-11, g-4_-11,
    g-5_-11, g-6_-11, g-7_-11, g-8_-11, g-9_-11, g-10_-11, g-11_-11, g-12_-11, g-13_-11, g-14_-11, g-15_-11, g-15_-12, g-15_-13,
    g-15_-14, g-15_-15, g-16_-15, g-17_-15, g-16_-15, g-15_-16, g-14_-17]
  segments:
  - [0, 19]
  - [19, 23]
  - [23, 42]
  - [42, 44]
  - [44, 47]
  landmarks: [trash_can1, desk3, refrigerator1, null, table1]
- id: office-floor-s1-d18
  text: head to the cabinets, go straight to the water fountain.
  start: {x: 10.0, y: 5.0, theta: 0.0}
  path: [g-16_-12, g-15_-12, g-15_-11, g-14_-11, g-13_-11, g-12_-11, g-11_-11, g-10_-10, g-10_-9, g-10_-8]
  segments:
  - [0, 5]
  - [5, 9]
  landmarks: [cabinet1, water_fountain2]
- id: office-floor-s1-d19
  text: go straight towards the microwave.
  start: {x: 22.0, y: 6.0, theta: 3.141593}
  path: [g-4_-11, g-5_-11, g-6_-11, g-7_-11, g-8_-11, g-9_-11, g-10_-11, g-11_-11, g-12_-11, g-13_-11, g-14_-11, g-15_-11,
    g-15_-12, g-15_-13, g-15_-14, g-16_-15]
  segments:
  - [0, 15]
  landmarks: [microwave1]
- id: office-floor-s1-d20
  text: walk to the fridge.
  start: {x: 1.0, y: 2.0, theta: 1.570796}
  path: [g-25_-15, g-25_-14, g-25_-13, g-24_-12, g-24_-11, g-23_-11, g-22_-11, g-21_-11, g-20_-11, g-19_-11, g-18_-11, g-17_-11,
    g-16_-11, g-15_-11, g-15_-12, g-15_-13, g-15_-14, g-15_-15]
  segments:
  - [0, 17]
  landmarks: [refrigerator1]
- id: office-floor-s1-d21
  text: turn right.
  start: {x: 32.0, y: 4.0, theta: 1.570796}
  path: [g6_-13, g7_-13, g8_-13]
  segments:
  - [0, 2]
  landmarks: [null]
- id: office-floor-s1-d22
  text: walk into the kitchen, turn right, go to the table, walk towards the whiteboard.
  start: {x: 12.0, y: 14.0, theta: 0.0}
  path: [g-14_-3, g-13_-3, g-12_-3, g-11_-2, g-10_-2, g-10_-3, g-10_-4, g-10_-5, g-10_-6, g-10_-7, g-10_-8, g-10_-9, g-10_-10,
    g-11_-10, g-12_-10, g-13_-10, g-14_-10, g-15_-11, g-15_-12, g-16_-12, g-17_-12, g-17_-13, g-17_-14, g-16_-15, g-15_-16,
    g-14_-17, g-14_-16, g-14_-15, g-14_-14, g-14_-13, g-15_-12, g-15_-11, g-16_-11, g-17_-10, g-18_-10, g-18_-9, g-18_-8,
    g-18_-7, g-18_-6, g-18_-5, g-18_-4, g-19_-3, g-19_-2]
  segments:
  - [0, 18]
  - [18, 20]
  - [20, 25]
  - [25, 42]
  landmarks: [room2, null, table1, whiteboard2]
- id: office-floor-s1-d23
  text: go towards the cabinets, walk past the trashcan.
  start: {x: 26.0, y: 14.0, theta: 3.141593}
  path: [g0_-3, g-1_-3, g-2_-3, g-3_-2, g-4_-1, g-5_-1, g-6_-1, g-7_-1, g-8_-2, g-9_-2, g-9_-3, g-9_-4, g-9_-5, g-9_-6, g-9_-7,
    g-9_-8, g-9_-9, g-9_-10, g-8_-10, g-7_-10, g-6_-10, g-5_-10, g-4_-10, g-3_-10, g-2_-10, g-1_-10, g0_-10]
  segments:
  - [0, 4]
  - [4, 26]
  landmarks: [cabinet8, trash_can1]
- id: office-floor-s1-d24
  text: walk past the whiteboard, walk to the phone, go to the fountain, go to the microwave, turn left.
  start: {x: 27.0, y: 19.0, theta: 1.570796}
  path: [g1_2, g1_1, g0_1, g-1_1, g-2_1, g-3_1, g-4_1, g-3_1, g-2_1, g-1_1, g0_1, g1_0, g1_-1, g1_-2, g1_-3, g1_-4, g1_-5,
    g1_-6, g1_-7, g1_-8, g1_-9, g1_-10, g0_-10, g-1_-10, g-2_-10, g-3_-10, g-4_-11, g-5_-11, g-6_-11, g-7_-11, g-8_-11, g-9_-10,
    g-9_-9, g-10_-8, g-10_-9, g-10_-10, g-11_-10, g-12_-10, g-13_-10, g-14_-10, g-15_-11, g-15_-12, g-15_-13, g-15_-14, g-16_-15,
    g-15_-16, g-14_-17]
  segments:
  - [0, 6]
  - [6, 26]
  - [26, 33]
  - [33, 44]
  - [44, 46]
  landmarks: [whiteboard1, phone1, water_fountain2, microwave1, null]
