world: office-floor-s1.yaml
directions:
- id: office-floor-s1-d1
  text: walk towards the whiteboard, go to the kitchen, turn left, go through the door, go towards the microwave.
  start: {x: 1.0, y: 11.0, theta: 3.141593}
  path: [g-25_-6, g-24_-6, g-23_-7, g-22_-8, g-21_-9, g-21_-10, g-20_-10, g-19_-10, g-19_-9, g-19_-8, g-19_-7, g-19_-6, g-19_-5,
    g-19_-4, g-19_-3, g-19_-2, g-19_-3, g-19_-4, g-19_-5, g-19_-6, g-19_-7, g-19_-8, g-19_-9, g-18_-10, g-17_-10, g-16_-10,
    g-15_-11, g-15_-12, g-14_-12, g-13_-12, g-14_-12, g-15_-12, g-15_-11, g-15_-10, g-15_-11, g-15_-12, g-15_-13, g-15_-14,
    g-16_-15]
  segments:
  - [0, 15]
  - [15, 27]
  - [27, 29]
  - [29, 33]
  - [33, 38]
  landmarks: [whiteboard2, room2, null, door2, microwave1]
- id: office-floor-s1-d2
  text: turn left to the cabinet, continue past the elevator, go towards the door after the mailbox.
  start: {x: 12.0, y: 0.0, theta: 0.0}
  path: [g-14_-17, g-14_-16, g-14_-15, g-14_-14, g-14_-13, g-15_-12, g-15_-11, g-14_-11, g-13_-11, g-12_-11, g-11_-11, g-10_-10,
    g-10_-9, g-10_-8, g-10_-7, g-10_-6, g-10_-5, g-10_-4, g-10_-3, g-10_-2, g-10_-1, g-10_0, g-11_0, g-12_0, g-13_0, g-14_0,
    g-13_0, g-12_0, g-11_0, g-10_0, g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0, g0_1, g1_1, g1_2, g1_3,
    g1_4, g2_5]
  segments:
  - [0, 9]
  - [9, 25]
  - [25, 44]
  landmarks: [cabinet1, elevator2, door14]
- id: office-floor-s1-d3
  text: turn left, turn right.
  start: {x: 24.0, y: 22.0, theta: -1.570796}
  path: [g-2_5, g-1_5, g0_5, g0_4, g0_3, g0_2]
  segments:
  - [0, 2]
  - [2, 5]
  landmarks: [null, null]
- id: office-floor-s1-d4
  text: go past the cabinet, go to the lounge, walk to the refrigerator.
  start: {x: 32.0, y: 6.0, theta: 1.570796}
  path: [g6_-11, g5_-11, g5_-12, g5_-13, g5_-14, g5_-15, g5_-16, g5_-15, g5_-14, g5_-13, g5_-12, g5_-11, g4_-11, g3_-11, g2_-11,
    g1_-11, g1_-12, g1_-11, g0_-11, g-1_-11, g-2_-11, g-3_-11, g-4_-11, g-5_-11, g-6_-11, g-7_-11, g-8_-11, g-9_-11, g-10_-11,
    g-11_-11, g-12_-11, g-13_-11, g-14_-11, g-15_-11, g-15_-12, g-15_-13, g-15_-14, g-15_-15]
  segments:
  - [0, 6]
  - [6, 16]
  - [16, 37]
  landmarks: [cabinet5, room5, refrigerator1]
- id: office-floor-s1-d5
  text: go through the door, turn left towards the microwave, turn left.
  start: {x: 22.0, y: 0.0, theta: 1.570796}
  path: [g-4_-17, g-4_-16, g-4_-15, g-4_-14, g-4_-13, g-3_-12, g-3_-11, g-3_-10, g-4_-10, g-5_-10, g-6_-10, g-7_-10, g-8_-10,
    g-9_-10, g-10_-10, g-11_-10, g-12_-10, g-13_-10, g-14_-10, g-15_-11, g-15_-12, g-15_-13, g-15_-14, g-16_-15, g-15_-16,
    g-14_-17]
  segments:
  - [0, 7]
  - [7, 23]
  - [23, 25]
  landmarks: [door4, microwave1, null]
- id: office-floor-s1-d6
  text: walk towards the trashcan, walk into the kitchen.
  start: {x: 17.0, y: 4.0, theta: 1.570796}
  path: [g-9_-13, g-10_-13, g-11_-12, g-11_-11, g-10_-11, g-9_-11, g-8_-11, g-7_-11, g-6_-10, g-5_-10, g-4_-10, g-3_-10, g-2_-10,
    g-3_-10, g-4_-10, g-5_-10, g-6_-10, g-7_-10, g-8_-10, g-9_-10, g-10_-10, g-11_-10, g-12_-10, g-13_-10, g-14_-10, g-15_-11,
    g-15_-12]
  segments:
  - [0, 12]
  - [12, 26]
  landmarks: [trash_can1, room2]
- id: office-floor-s1-d7
  text: go through the door near the phone, head to the intersection.
  start: {x: 14.0, y: 11.0, theta: 3.141593}
  path: [g-12_-6, g-12_-5, g-12_-4, g-12_-3, g-11_-2, g-10_-2, g-10_-3, g-10_-4, g-9_-5, g-9_-6, g-9_-7, g-9_-8, g-9_-9, g-9_-10,
    g-8_-10, g-7_-10, g-6_-11, g-5_-11, g-4_-11, g-3_-11, g-3_-12, g-3_-13, g-3_-12, g-3_-11, g-2_-11, g-1_-11, g0_-11, g1_-11]
  segments:
  - [0, 21]
  - [21, 27]
  landmarks: [door4, intersection8]
- id: office-floor-s1-d8
  text: walk towards the mailbox, turn right to the phone.
  start: {x: 4.0, y: 20.0, theta: 3.141593}
  path: [g-22_3, g-21_2, g-21_1, g-20_1, g-19_1, g-18_1, g-17_1, g-16_1, g-15_1, g-14_1, g-13_1, g-12_1, g-11_1, g-10_1, g-9_1,
    g-8_1, g-7_1, g-6_1, g-5_1, g-4_1, g-3_1, g-2_1, g-1_1, g0_1, g1_0, g1_-1, g1_-2, g1_-3, g1_-4, g1_-5, g1_-6, g1_-7, g1_-8,
    g1_-9, g1_-10, g0_-10, g-1_-10, g-2_-10, g-3_-10, g-4_-11]
  segments:
  - [0, 23]
  - [23, 39]
  landmarks: [mailbox1, phone1]
- id: office-floor-s1-d9
  text: turn left towards the elevator, go through the door near the phone.
  start: {x: 34.0, y: 20.0, theta: 1.570796}
  path: [g8_3, g7_3, g6_3, g5_3, g4_4, g3_5, g2_5, g2_4, g2_3, g2_2, g1_1, g0_0, g1_0, g1_-1, g1_-2, g1_-3, g1_-4, g1_-5,
    g1_-6, g1_-7, g1_-8, g1_-9, g1_-10, g0_-10, g-1_-10, g-2_-10, g-3_-11, g-3_-12, g-3_-13]
  segments:
  - [0, 11]
  - [11, 28]
  landmarks: [elevator1, door4]
- id: office-floor-s1-d10
  text: turn left, walk into the bathroom.
  start: {x: 29.0, y: 15.0, theta: -1.570796}
  path: [g3_-2, g4_-2, g5_-2, g6_-2, g7_-2, g6_-3, g5_-4, g4_-5, g3_-6, g2_-6, g2_-5, g2_-4, g2_-3, g2_-2, g2_-1, g1_0, g0_0,
    g-1_0, g-2_0, g-3_0, g-4_0, g-5_1, g-5_2]
  segments:
  - [0, 4]
  - [4, 22]
  landmarks: [null, room13]
- id: office-floor-s1-d11
  text: go towards the door after the trashcan, walk to the microwave, go through the door.
  start: {x: 18.0, y: 12.0, theta: -1.570796}
  path: [g-8_-5, g-8_-4, g-8_-3, g-8_-2, g-9_-2, g-9_-3, g-9_-4, g-9_-5, g-9_-6, g-9_-7, g-9_-8, g-9_-9, g-9_-10, g-8_-10,
    g-7_-10, g-6_-10, g-5_-10, g-4_-10, g-3_-10, g-2_-10, g-1_-10, g0_-10, g1_-11, g0_-11, g-1_-11, g-2_-11, g-3_-11, g-4_-11,
    g-5_-11, g-6_-11, g-7_-11, g-8_-11, g-9_-11, g-10_-11, g-11_-11, g-12_-11, g-13_-11, g-14_-11, g-15_-11, g-15_-12, g-15_-13,
    g-15_-14, g-16_-15, g-16_-14, g-16_-13, g-15_-12, g-15_-11, g-15_-10]
  segments:
  - [0, 22]
  - [22, 42]
  - [42, 47]
  landmarks: [door5, microwave1, door2]
- id: office-floor-s1-d12
  text: walk into the conference room.
  start: {x: 25.0, y: 1.0, theta: -1.570796}
  path: [g-1_-16, g-1_-15, g-1_-14, g-2_-13, g-3_-12, g-3_-11, g-2_-10, g-1_-10, g0_-10, g1_-10, g1_-9, g1_-8, g1_-7, g2_-6,
    g3_-6]
  segments:
  - [0, 14]
  landmarks: [room10]
- id: office-floor-s1-d13
  text: go through the door, walk to the door after the trash can.
  start: {x: 12.0, y: 0.0, theta: 3.141593}
  path: [g-14_-17, g-14_-16, g-14_-15, g-14_-14, g-14_-13, g-15_-12, g-15_-11, g-15_-10, g-14_-10, g-13_-10, g-12_-10, g-11_-10,
    g-10_-10, g-9_-10, g-8_-10, g-7_-10, g-6_-10, g-5_-10, g-4_-10, g-3_-10, g-2_-10, g-1_-10, g0_-10, g1_-11]
  segments:
  - [0, 7]
  - [7, 23]
  landmarks: [door2, door5]
- id: office-floor-s1-d14
  text: go to the phone, walk towards the microwave.
  start: {x: 19.0, y: 12.0, theta: -1.570796}
  path: [g-7_-5, g-7_-4, g-7_-3, g-8_-2, g-9_-2, g-9_-3, g-9_-4, g-9_-5, g-9_-6, g-9_-7, g-9_-8, g-9_-9, g-9_-10, g-8_-10,
    g-7_-10, g-6_-10, g-5_-10, g-4_-11, g-5_-11, g-6_-11, g-7_-11, g-8_-11, g-9_-11, g-10_-11, g-11_-11, g-12_-11, g-13_-11,
    g-14_-11, g-15_-11, g-15_-12, g-15_-13, g-15_-14, g-16_-15]
  segments:
  - [0, 17]
  - [17, 32]
  landmarks: [phone1, microwave1]
- id: office-floor-s1-d15
  text: turn left, turn left.
  start: {x: 4.0, y: 0.0, theta: 0.0}
  path: [g-22_-17, g-22_-16, g-22_-15, g-22_-14, g-22_-13, g-23_-13, g-24_-13, g-25_-13]
  segments:
  - [0, 4]
  - [4, 7]
  landmarks: [null, null]
- id: office-floor-s1-d16
  text: walk to the mailbox.
  start: {x: 33.0, y: 3.0, theta: -1.570796}
  path: [g7_-14, g6_-13, g5_-12, g5_-11, g4_-11, g3_-11, g2_-10, g2_-9, g2_-8, g2_-7, g2_-6, g2_-5, g2_-4, g2_-3, g2_-2, g2_-1,
    g1_0, g0_1]
  segments:
  - [0, 17]
  landmarks: [mailbox1]
- id: office-floor-s1-d17
  text: go into the kitchen, walk into the bathroom.
  start: {x: 11.0, y: 16.0, theta: 3.141593}
  path: [g-15_-1, g-14_-1, g-13_-1, g-12_-1, g-11_-2, g-10_-2, g-10_-3, g-10_-4, g-10_-5, g-10_-6, g-10_-7, g-10_-8, g-10_-9,
    g-10_-10, g-11_-10, g-12_-10, g-13_-10, g-14_-10, g-15_-11, g-15_-12, g-15_-11, g-14_-11, g-13_-11, g-12_-11, g-11_-11,
    g-10_-10, g-10_-9, g-10_-8, g-10_-7, g-10_-6, g-10_-5, g-10_-4, g-10_-3, g-10_-2, g-10_-1, g-9_0, g-8_0, g-7_0, g-6_0,
    g-5_1, g-5_2]
  segments:
  - [0, 19]
  - [19, 40]
  landmarks: [room2, room13]
- id: office-floor-s1-d18
  text: go to the lounge, walk towards the water fountain.
  start: {x: 13.0, y: 6.0, theta: 1.570796}
  path: [g-13_-11, g-12_-11, g-11_-11, g-10_-11, g-9_-11, g-8_-11, g-7_-11, g-6_-11, g-5_-11, g-4_-11, g-3_-11, g-2_-11, g-1_-11,
    g0_-11, g1_-11, g1_-12, g1_-11, g0_-11, g-1_-11, g-2_-11, g-3_-11, g-4_-11, g-5_-11, g-6_-11, g-7_-11, g-8_-11, g-9_-10,
    g-9_-9, g-10_-8]
  segments:
  - [0, 15]
  - [15, 28]
  landmarks: [room5, water_fountain2]
- id: office-floor-s1-d19
  text: turn right, turn left, walk towards the whiteboard.
  start: {x: 24.0, y: 21.0, theta: 3.141593}
  path: [g-2_4, g-2_5, g-2_6, g-3_6, g-4_6, g-5_6, g-5_5, g-5_4, g-5_3, g-5_2, g-5_1, g-4_1, g-3_1, g-2_1, g-1_1]
  segments:
  - [0, 2]
  - [2, 5]
  - [5, 14]
  landmarks: [null, null, whiteboard1]
- id: office-floor-s1-d20
  text: go towards the desk, walk past the whiteboard, go to the door after the trash.
  start: {x: 0.0, y: 20.0, theta: -1.570796}
  path: [g-26_3, g-25_3, g-24_3, g-23_3, g-22_3, g-21_2, g-21_1, g-20_1, g-19_0, g-19_-1, g-19_-2, g-19_-3, g-19_-4, g-19_-5,
    g-19_-6, g-19_-7, g-19_-8, g-19_-9, g-18_-10, g-17_-10, g-16_-10, g-15_-10, g-14_-10, g-13_-10, g-12_-10, g-11_-10, g-10_-10,
    g-9_-10, g-8_-10, g-7_-10, g-6_-10, g-5_-10, g-4_-10, g-3_-10, g-2_-10, g-1_-10, g0_-10, g1_-11]
  segments:
  - [0, 3]
  - [3, 13]
  - [13, 37]
  landmarks: [desk8, whiteboard2, door5]
- id: office-floor-s1-d21
  text: turn left.
  start: {x: 20.0, y: 10.0, theta: 1.570796}
  path: [g-6_-7, g-7_-7, g-8_-7]
  segments:
  - [0, 2]
  landmarks: [null]
- id: office-floor-s1-d22
  text: turn right to the trashcan, go through the door.
  start: {x: 20.0, y: 23.0, theta: 0.0}
  path: [g-6_6, g-6_5, g-6_4, g-6_3, g-5_2, g-5_1, g-4_1, g-3_1, g-2_0, g-1_0, g0_0, g1_0, g1_-1, g1_-2, g1_-3, g1_-4, g1_-5,
    g1_-6, g1_-7, g1_-8, g1_-9, g1_-10, g0_-10, g-1_-10, g-2_-10, g-3_-11, g-3_-12, g-3_-13]
  segments:
  - [0, 24]
  - [24, 27]
  landmarks: [trash_can1, door4]
- id: office-floor-s1-d23
  text: continue past the cabinets, walk into the bathroom.
  start: {x: 10.0, y: 5.0, theta: 0.0}
  path: [g-16_-12, g-15_-12, g-15_-11, g-14_-11, g-13_-11, g-12_-11, g-11_-11, g-10_-11, g-10_-10, g-10_-9, g-10_-8, g-10_-7,
    g-10_-6, g-10_-5, g-10_-4, g-10_-3, g-10_-2, g-10_-1, g-9_0, g-8_0, g-7_0, g-6_0, g-5_1, g-5_2]
  segments:
  - [0, 7]
  - [7, 23]
  landmarks: [cabinet1, room13]
- id: office-floor-s1-d24
  text: go through the door, head to the mailbox, turn right, go towards the whiteboard, go to the staircase.
  start: {x: 14.0, y: 5.0, theta: 0.0}
  path: [g-12_-12, g-11_-12, g-11_-11, g-11_-10, g-10_-10, g-10_-9, g-10_-8, g-10_-7, g-10_-6, g-10_-5, g-10_-4, g-10_-3,
    g-10_-2, g-10_-1, g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0, g0_1, g1_0, g2_-1, g1_0, g0_0, g-1_1,
    g0_1, g1_1, g1_2, g1_3, g1_4, g1_5, g1_6]
  segments:
  - [0, 3]
  - [3, 23]
  - [23, 25]
  - [25, 28]
  - [28, 35]
  landmarks: [door3, mailbox1, null, whiteboard1, stairs1]
