world: office-floor-s3.yaml
directions:
- id: office-floor-s3-d1
  text: head to the fridge, continue past the elevator.
  start: {x: 21.0, y: 16.0, theta: 0.0}
  path: [g2_5, g2_4, g2_3, g2_2, g2_1, g2_0, g1_0, g0_0, g-1_0, g-2_0, g-3_0, g-4_0, g-5_0, g-6_-1, g-6_-2, g-6_-3, g-6_-4,
    g-6_-5, g-6_-6, g-7_-7, g-8_-7, g-9_-7, g-10_-8, g-11_-9, g-10_-9, g-9_-8, g-8_-7, g-7_-7, g-7_-6, g-6_-5, g-6_-4, g-6_-3,
    g-6_-2, g-6_-1]
  segments:
  - [0, 23]
  - [23, 33]
  landmarks: [refrigerator1, elevator1]
- id: office-floor-s3-d2
  text: walk towards the stairs, go towards the intersection.
  start: {x: 36.0, y: 18.0, theta: 0.0}
  path: [g17_7, g17_6, g17_5, g17_4, g17_3, g17_2, g17_1, g17_0, g18_-1, g17_-1, g16_-1, g15_-1, g14_-1, g13_-1, g12_-1, g11_-1,
    g10_-1, g9_-1, g8_-1, g7_-1, g6_-1, g5_-1, g4_-1]
  segments:
  - [0, 8]
  - [8, 22]
  landmarks: [stairs1, intersection3]
- id: office-floor-s3-d3
  text: go through the door, go to the elevator.
  start: {x: 33.0, y: 14.0, theta: -1.570796}
  path: [g14_3, g15_3, g16_2, g17_1, g17_0, g17_-1, g16_-1, g15_-1, g14_-1, g13_-1, g12_-1, g11_-1, g10_-1, g9_-1, g8_-1,
    g7_-1, g6_-1, g5_-1, g4_-1, g3_-1, g2_-1, g1_-1, g0_-1, g-1_-1, g-2_-1, g-3_-1, g-4_-1, g-5_-1, g-6_-1, g-6_-2, g-6_-3]
  segments:
  - [0, 5]
  - [5, 30]
  landmarks: [door13, elevator1]
- id: office-floor-s3-d4
  text: go straight to the desk, turn right, go towards the door that is after the phone, go to the elevator, go straight
    towards the fridge.
  start: {x: 32.0, y: 0.0, theta: 1.570796}
  path: [g13_-11, g13_-10, g13_-9, g13_-8, g12_-7, g11_-6, g12_-5, g13_-4, g14_-3, g15_-2, g16_-2, g17_-2, g17_-1, g16_-1,
    g15_-1, g14_-1, g13_-1, g12_-1, g11_-1, g10_-1, g9_-1, g8_0, g7_0, g6_0, g5_0, g4_0, g3_0, g2_0, g1_0, g0_0, g-1_0, g-2_0,
    g-3_0, g-4_0, g-5_0, g-6_-1, g-6_-2, g-6_-3, g-6_-4, g-6_-5, g-6_-6, g-7_-7, g-8_-7, g-9_-7, g-10_-8, g-11_-9]
  segments:
  - [0, 5]
  - [5, 9]
  - [9, 21]
  - [21, 37]
  - [37, 45]
  landmarks: [desk4, null, door12, elevator1, refrigerator1]
- id: office-floor-s3-d5
  text: go into the conference room, turn right, walk past the staircase.
  start: {x: 5.0, y: 16.0, theta: 0.0}
  path: [g-14_5, g-14_4, g-15_3, g-16_2, g-17_1, g-17_0, g-16_0, g-15_0, g-14_0, g-13_0, g-12_0, g-11_0, g-10_0, g-9_0, g-8_0,
    g-7_0, g-7_1, g-7_2, g-7_3, g-7_4, g-8_4, g-8_5, g-8_6, g-8_7, g-8_8, g-8_7, g-8_6, g-8_5, g-8_4, g-7_4, g-7_5, g-7_6,
    g-7_7]
  segments:
  - [0, 20]
  - [20, 24]
  - [24, 32]
  landmarks: [room9, null, stairs2]
- id: office-floor-s3-d6
  text: go to the stair.
  start: {x: 2.0, y: 2.0, theta: 0.0}
  path: [g-17_-9, g-17_-8, g-17_-7, g-17_-6, g-17_-5, g-17_-4, g-17_-3, g-18_-2, g-18_-1, g-17_-1, g-16_-1, g-15_-1, g-14_-1,
    g-13_-1, g-12_-1, g-11_-1, g-10_-1, g-9_-1, g-8_-1, g-7_0, g-7_1, g-7_2, g-7_3, g-7_4, g-7_5]
  segments:
  - [0, 24]
  landmarks: [stairs2]
- id: office-floor-s3-d7
  text: turn left towards the desk, walk to the cabinets, head to the intersection.
  start: {x: 29.0, y: 1.0, theta: 0.0}
  path: [g10_-10, g10_-9, g10_-8, g10_-7, g11_-6, g11_-5, g11_-4, g12_-3, g13_-3, g14_-3, g15_-3, g16_-3, g17_-2, g17_-1,
    g16_-1, g15_-1, g14_-1, g13_-1, g12_-1, g11_-1, g10_-1, g9_-1, g8_-1, g7_-1, g6_-1, g5_-1, g4_-1]
  segments:
  - [0, 4]
  - [4, 7]
  - [7, 26]
  landmarks: [desk4, cabinet4, intersection3]
- id: office-floor-s3-d8
  text: walk into the bathroom, walk into the lounge, head to the trashcan.
  start: {x: 7.0, y: 14.0, theta: -1.570796}
  path: [g-12_3, g-11_3, g-10_3, g-9_3, g-8_4, g-7_4, g-7_3, g-7_2, g-7_1, g-7_0, g-8_0, g-9_0, g-10_0, g-11_0, g-12_0, g-13_-1,
    g-13_-2, g-13_-1, g-12_-1, g-11_-1, g-10_-1, g-9_-1, g-8_-1, g-7_0, g-6_1, g-6_2, g-6_3, g-6_4, g-6_5, g-6_6, g-6_7, g-5_7,
    g-6_7, g-6_6, g-6_5, g-6_4, g-6_3, g-6_2, g-6_1, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0, g0_0, g1_0, g2_0, g3_0]
  segments:
  - [0, 16]
  - [16, 31]
  - [31, 48]
  landmarks: [room2, room10, trash_can1]
- id: office-floor-s3-d9
  text: turn left, walk towards the fridge.
  start: {x: 24.0, y: 10.0, theta: 1.570796}
  path: [g5_-1, g4_-1, g3_-1, g2_-1, g1_-1, g0_-1, g-1_-1, g-2_-1, g-3_-1, g-4_-1, g-5_-1, g-6_-1, g-6_-2, g-6_-3, g-6_-4,
    g-6_-5, g-6_-6, g-7_-7, g-8_-7, g-9_-7, g-10_-8, g-11_-9]
  segments:
  - [0, 2]
  - [2, 21]
  landmarks: [null, refrigerator1]
- id: office-floor-s3-d10
  text: turn left towards the trashcan, go to the elevator, walk towards the refrigerator.
  start: {x: 26.0, y: 5.0, theta: 1.570796}
  path: [g7_-6, g6_-5, g5_-5, g5_-4, g5_-3, g5_-2, g4_-1, g3_0, g2_0, g1_0, g0_0, g-1_0, g-2_0, g-3_0, g-4_0, g-5_0, g-6_-1,
    g-6_-2, g-6_-3, g-6_-4, g-6_-5, g-6_-6, g-7_-7, g-8_-7, g-9_-7, g-10_-8, g-11_-9]
  segments:
  - [0, 7]
  - [7, 18]
  - [18, 26]
  landmarks: [trash_can1, elevator1, refrigerator1]
- id: office-floor-s3-d11
  text: go to the door after the trashcan, walk straight to the refrigerator.
  start: {x: 26.0, y: 12.0, theta: 1.570796}
  path: [g7_1, g8_1, g8_0, g7_0, g6_0, g5_0, g4_0, g3_0, g2_0, g1_0, g0_0, g-1_0, g-2_0, g-3_0, g-4_0, g-5_0, g-6_-1, g-6_-2,
    g-6_-3, g-6_-4, g-6_-5, g-6_-6, g-7_-7, g-8_-7, g-9_-7, g-10_-8, g-11_-9]
  segments:
  - [0, 8]
  - [8, 26]
  landmarks: [door11, refrigerator1]
- id: office-floor-s3-d12
  text: go to the elevator, go to the trash can, go through the door.
  start: {x: 23.0, y: 18.0, theta: -1.570796}
  path: [g4_7, g4_6, g4_5, g4_4, g4_3, g3_2, g2_1, g2_0, g1_0, g0_0, g-1_0, g-2_0, g-3_0, g-4_0, g-5_0, g-6_-1, g-6_-2, g-6_-3,
    g-6_-2, g-6_-1, g-5_-1, g-4_-1, g-3_-1, g-2_-1, g-1_-1, g0_-1, g1_-1, g2_-1, g3_0, g2_0, g2_1, g2_2]
  segments:
  - [0, 17]
  - [17, 28]
  - [28, 31]
  landmarks: [elevator1, trash_can1, door11]
- id: office-floor-s3-d13
  text: go into the conference room, go to the kitchen.
  start: {x: 18.0, y: 1.0, theta: 3.141593}
  path: [g-1_-10, g-2_-9, g-3_-8, g-4_-7, g-5_-6, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2, g-6_-1, g-6_0, g-6_1, g-6_2, g-6_3,
    g-7_4, g-8_4, g-7_4, g-7_3, g-7_2, g-7_1, g-7_0, g-7_-1, g-7_-2, g-7_-3, g-7_-4, g-7_-5, g-7_-6, g-7_-7, g-8_-7]
  segments:
  - [0, 16]
  - [16, 29]
  landmarks: [room9, room3]
- id: office-floor-s3-d14
  text: walk past the couch, turn right to the elevator.
  start: {x: 19.0, y: 12.0, theta: 3.141593}
  path: [g0_1, g-1_1, g-2_1, g-3_1, g-4_1, g-5_1, g-5_2, g-5_3, g-5_4, g-5_5, g-5_6, g-5_7, g-6_7, g-6_6, g-6_5, g-6_4, g-6_3,
    g-6_2, g-6_1, g-6_0, g-6_-1, g-6_-2, g-6_-3]
  segments:
  - [0, 5]
  - [5, 22]
  landmarks: [couch2, elevator1]
- id: office-floor-s3-d15
  text: turn right, turn right, go into the lounge.
  start: {x: 28.0, y: 6.0, theta: -1.570796}
  path: [g9_-5, g8_-5, g7_-5, g6_-5, g5_-5, g5_-4, g5_-3, g5_-2, g4_-1, g3_-1, g2_-1, g1_-1, g0_-1, g-1_-1, g-2_-1, g-3_0,
    g-4_0, g-5_0, g-6_0, g-6_1, g-6_2, g-6_3, g-6_4, g-6_5, g-6_6, g-6_7, g-5_7]
  segments:
  - [0, 4]
  - [4, 7]
  - [7, 26]
  landmarks: [null, null, room10]
- id: office-floor-s3-d16
  text: go through the door, head to the door after the trash can, go towards the elevator.
  start: {x: 10.0, y: 8.0, theta: 0.0}
  path: [g-9_-3, g-9_-4, g-9_-5, g-9_-6, g-8_-7, g-7_-7, g-6_-7, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2, g-6_-1, g-5_-1, g-4_-1,
    g-3_-1, g-2_-1, g-1_-1, g0_-1, g1_-1, g2_-1, g3_0, g4_0, g5_0, g6_0, g7_0, g8_0, g7_0, g6_0, g5_0, g4_0, g3_0, g2_0, g1_0,
    g0_0, g-1_0, g-2_0, g-3_0, g-4_0, g-5_0, g-6_-1, g-6_-2, g-6_-3]
  segments:
  - [0, 6]
  - [6, 26]
  - [26, 42]
  landmarks: [door3, door12, elevator1]
- id: office-floor-s3-d17
  text: turn left, go to the phone, go through the door near the phone.
  start: {x: 34.0, y: 1.0, theta: 1.570796}
  path: [g15_-10, g14_-10, g13_-10, g13_-9, g13_-8, g13_-7, g14_-6, g15_-5, g16_-4, g16_-3, g17_-2, g17_-1, g16_-1, g15_-1,
    g16_-1, g17_-1, g17_-2, g17_-3]
  segments:
  - [0, 2]
  - [2, 13]
  - [13, 17]
  landmarks: [null, phone1, door7]
- id: office-floor-s3-d18
  text: turn left to the mailbox, head to the elevator.
  start: {x: 12.0, y: 2.0, theta: 0.0}
  path: [g-7_-9, g-7_-8, g-7_-7, g-7_-6, g-7_-5, g-7_-4, g-7_-3, g-7_-2, g-6_-1, g-5_0, g-6_-1, g-6_-2, g-6_-3]
  segments:
  - [0, 9]
  - [9, 12]
  landmarks: [mailbox1, elevator1]
- id: office-floor-s3-d19
  text: turn left, turn right, walk towards the elevator.
  start: {x: 2.0, y: 2.0, theta: 3.141593}
  path: [g-17_-9, g-17_-10, g-17_-11, g-18_-11, g-19_-11, g-19_-10, g-19_-9, g-19_-8, g-19_-7, g-19_-6, g-19_-5, g-19_-4,
    g-19_-3, g-18_-2, g-18_-1, g-17_-1, g-16_-1, g-15_-1, g-14_-1, g-13_-1, g-12_-1, g-11_-1, g-10_-1, g-9_-1, g-8_-1, g-7_-1,
    g-7_-2, g-6_-3]
  segments:
  - [0, 2]
  - [2, 4]
  - [4, 27]
  landmarks: [null, null, elevator1]
- id: office-floor-s3-d20
  text: go to the trash can, go straight towards the mailbox, walk to the microwave.
  start: {x: 28.0, y: 15.0, theta: 3.141593}
  path: [g9_4, g9_3, g9_2, g8_1, g8_0, g7_0, g6_0, g5_0, g4_0, g3_0, g2_0, g1_0, g0_0, g-1_0, g-2_0, g-3_0, g-4_0, g-5_0,
    g-6_-1, g-6_-2, g-6_-3, g-6_-4, g-6_-5, g-6_-6, g-7_-7, g-8_-7, g-8_-8, g-9_-9, g-10_-10, g-11_-11]
  segments:
  - [0, 9]
  - [9, 17]
  - [17, 29]
  landmarks: [trash_can1, mailbox1, microwave1]
- id: office-floor-s3-d21
  text: go through the door, turn right towards the intersection, go through the door, head to the trashcan, go into the lounge.
  start: {x: 26.0, y: 15.0, theta: 0.0}
  path: [g7_4, g7_3, g7_2, g8_1, g8_0, g8_-1, g7_-1, g6_-1, g5_-1, g4_-1, g3_-1, g2_0, g2_1, g2_2, g2_1, g2_0, g3_0, g2_0,
    g1_0, g0_0, g-1_0, g-2_0, g-3_0, g-4_0, g-5_0, g-6_0, g-6_1, g-6_2, g-6_3, g-6_4, g-6_5, g-6_6, g-6_7, g-5_7]
  segments:
  - [0, 5]
  - [5, 9]
  - [9, 13]
  - [13, 16]
  - [16, 33]
  landmarks: [door12, intersection3, door11, trash_can1, room10]
- id: office-floor-s3-d22
  text: walk to the mailbox, turn left to the elevator.
  start: {x: 35.0, y: 10.0, theta: 0.0}
  path: [g16_-1, g15_-1, g14_-1, g13_-1, g12_-1, g11_-1, g10_-1, g9_-1, g8_-1, g7_-1, g6_-1, g5_-1, g4_-1, g3_-1, g2_-1, g1_-1,
    g0_-1, g-1_-1, g-2_-1, g-3_-1, g-4_-1, g-5_0, g-6_-1, g-6_-2, g-6_-3]
  segments:
  - [0, 21]
  - [21, 24]
  landmarks: [mailbox1, elevator1]
- id: office-floor-s3-d23
  text: walk into the bathroom, go towards the trash can, go through the door, head to the desk, go to the bathroom.
  start: {x: 12.0, y: 10.0, theta: 3.141593}
  path: [g-7_-1, g-8_-1, g-9_-1, g-10_-1, g-11_-1, g-12_-1, g-13_-1, g-13_-2, g-13_-1, g-12_-1, g-11_-1, g-10_-1, g-9_-1,
    g-8_-1, g-7_-1, g-6_-1, g-5_-1, g-4_-1, g-3_-1, g-2_-1, g-1_-1, g0_-1, g1_-1, g2_-1, g3_0, g2_0, g2_1, g2_2, g3_2, g4_3,
    g5_4, g6_5, g5_4, g4_3, g3_2, g2_1, g2_0, g3_0, g4_-1, g4_-2, g4_-3, g4_-4, g5_-5, g6_-5]
  segments:
  - [0, 7]
  - [7, 24]
  - [24, 27]
  - [27, 31]
  - [31, 43]
  landmarks: [room2, trash_can1, door11, desk6, room6]
- id: office-floor-s3-d24
  text: go into the lounge, turn right, go to the microwave, walk past the whiteboard, head to the phone.
  start: {x: 16.0, y: 5.0, theta: 0.0}
  path: [g-3_-6, g-4_-6, g-5_-6, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2, g-6_-1, g-6_0, g-6_1, g-6_2, g-6_3, g-6_4, g-6_5,
    g-6_6, g-6_7, g-5_7, g-5_6, g-5_5, g-5_4, g-5_5, g-5_6, g-5_7, g-6_7, g-6_6, g-6_5, g-6_4, g-6_3, g-6_2, g-6_1, g-6_0,
    g-6_-1, g-6_-2, g-6_-3, g-6_-4, g-6_-5, g-6_-6, g-7_-7, g-8_-7, g-8_-8, g-9_-9, g-10_-10, g-11_-11, g-11_-10, g-10_-9,
    g-9_-8, g-8_-7, g-7_-7, g-7_-6, g-7_-5, g-7_-4, g-7_-3, g-7_-2, g-7_-1, g-6_-1, g-5_-1, g-4_-1, g-3_-1, g-2_-1, g-1_-1,
    g0_-1, g1_-1, g2_-1, g3_-1, g4_-1, g5_-1, g6_-1, g7_-1, g8_-1, g9_-1, g10_-1, g11_-1, g12_-1, g13_-1, g14_-1, g15_-1]
  segments:
  - [0, 17]
  - [17, 20]
  - [20, 43]
  - [43, 54]
  - [54, 76]
  landmarks: [room10, null, microwave1, whiteboard1, phone1]
