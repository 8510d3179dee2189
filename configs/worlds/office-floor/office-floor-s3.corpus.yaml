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
  text: go through the door near the phone, walk towards the door after the phone.
  start: {x: 36.0, y: 18.0, theta: 0.0}
  path: [g17_7, g17_6, g17_5, g17_4, g17_3, g17_2, g17_1, g17_0, g17_-1, g17_-2, g17_-3, g17_-2, g17_-1, g16_-1, g15_-1, g14_-1,
    g13_-1, g12_-1, g11_-1, g10_-1, g9_-1, g8_0]
  segments:
  - [0, 10]
  - [10, 21]
  landmarks: [door7, door12]
- id: office-floor-s3-d3
  text: go through the door near the phone, turn left towards the trash can.
  start: {x: 32.0, y: 0.0, theta: 1.570796}
  path: [g13_-11, g13_-10, g13_-9, g13_-8, g14_-7, g15_-6, g16_-5, g16_-4, g16_-3, g17_-2, g17_-1, g17_0, g16_0, g15_0, g14_0,
    g13_0, g12_0, g11_0, g10_0, g9_0, g8_0, g7_0, g6_0, g5_0, g4_0, g3_0]
  segments:
  - [0, 11]
  - [11, 25]
  landmarks: [door7, trash_can1]
- id: office-floor-s3-d4
  text: head to the phone, go to the elevator, go straight towards the fridge.
  start: {x: 27.0, y: 16.0, theta: 3.141593}
  path: [g8_5, g8_4, g8_3, g8_2, g8_1, g8_0, g9_0, g10_0, g11_0, g12_0, g13_0, g14_0, g15_-1, g14_-1, g13_-1, g12_-1, g11_-1,
    g10_-1, g9_-1, g8_-1, g7_-1, g6_-1, g5_-1, g4_-1, g3_-1, g2_-1, g1_-1, g0_-1, g-1_-1, g-2_-1, g-3_-1, g-4_-1, g-5_-1,
    g-6_-1, g-6_-2, g-6_-3, g-6_-4, g-6_-5, g-6_-6, g-7_-7, g-8_-7, g-9_-7, g-10_-8, g-11_-9]
  segments:
  - [0, 12]
  - [12, 35]
  - [35, 43]
  landmarks: [phone1, elevator1, refrigerator1]
- id: office-floor-s3-d5
  text: go into the conference room, turn right, turn left.
  start: {x: 5.0, y: 16.0, theta: 0.0}
  path: [g-14_5, g-14_4, g-15_3, g-16_2, g-17_1, g-17_0, g-16_0, g-15_0, g-14_0, g-13_0, g-12_0, g-11_0, g-10_0, g-9_0, g-8_0,
    g-7_0, g-7_1, g-7_2, g-7_3, g-7_4, g-8_4, g-8_5, g-8_6, g-8_7, g-9_7, g-10_7, g-11_7, g-12_7]
  segments:
  - [0, 20]
  - [20, 23]
  - [23, 27]
  landmarks: [room9, null, null]
- id: office-floor-s3-d6
  text: turn right, go to the phone, head to the intersection.
  start: {x: 21.0, y: 4.0, theta: 3.141593}
  path: [g2_-7, g2_-6, g2_-5, g2_-6, g3_-7, g4_-7, g4_-6, g4_-5, g4_-4, g4_-3, g5_-2, g5_-1, g6_-1, g7_-1, g8_-1, g9_-1, g10_-1,
    g11_-1, g12_-1, g13_-1, g14_-1, g15_-1, g14_-1, g13_-1, g12_-1, g11_-1, g10_-1, g9_-1, g8_-1, g7_-1, g6_-1, g5_-1, g4_-1]
  segments:
  - [0, 2]
  - [2, 21]
  - [21, 32]
  landmarks: [null, phone1, intersection3]
- id: office-floor-s3-d7
  text: turn right, go through the door, go to the lounge.
  start: {x: 10.0, y: 7.0, theta: 0.0}
  path: [g-9_-4, g-9_-5, g-9_-6, g-9_-7, g-9_-8, g-8_-7, g-7_-7, g-6_-7, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2, g-6_-1, g-6_0,
    g-6_1, g-6_2, g-6_3, g-6_4, g-6_5, g-6_6, g-6_7, g-5_7]
  segments:
  - [0, 4]
  - [4, 7]
  - [7, 22]
  landmarks: [null, door3, room10]
- id: office-floor-s3-d8
  text: go through the door near the phone, head to the trash can.
  start: {x: 30.0, y: 1.0, theta: 1.570796}
  path: [g11_-10, g11_-9, g11_-8, g12_-7, g13_-6, g14_-5, g15_-4, g16_-3, g17_-2, g17_-1, g17_0, g16_0, g15_0, g14_0, g13_0,
    g12_0, g11_0, g10_0, g9_0, g8_0, g7_0, g6_0, g5_0, g4_0, g3_0]
  segments:
  - [0, 10]
  - [10, 24]
  landmarks: [door7, trash_can1]
- id: office-floor-s3-d9
  text: turn left, go through the door, go through the door near the trash can, go into the bathroom, turn left.
  start: {x: 34.0, y: 5.0, theta: 0.0}
  path: [g15_-6, g15_-5, g15_-4, g16_-3, g17_-2, g17_-1, g17_0, g16_0, g15_0, g14_0, g13_0, g12_0, g11_0, g10_0, g9_0, g8_0,
    g7_0, g6_0, g5_0, g4_0, g3_0, g2_0, g2_1, g2_2, g2_1, g2_0, g3_0, g4_-1, g4_-2, g4_-3, g4_-4, g5_-5, g6_-5, g6_-4, g6_-3,
    g6_-2]
  segments:
  - [0, 2]
  - [2, 6]
  - [6, 23]
  - [23, 32]
  - [32, 35]
  landmarks: [null, door7, door11, room6, null]
- id: office-floor-s3-d10
  text: head to the mailbox, walk towards the stair, go through the door.
  start: {x: 4.0, y: 6.0, theta: 1.570796}
  path: [g-15_-5, g-15_-4, g-14_-3, g-13_-2, g-13_-1, g-12_-1, g-11_0, g-10_0, g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-6_0, g-6_1,
    g-6_2, g-6_3, g-6_4, g-7_5, g-7_4, g-8_4, g-9_4]
  segments:
  - [0, 12]
  - [12, 18]
  - [18, 21]
  landmarks: [mailbox1, stairs2, door9]
- id: office-floor-s3-d11
  text: turn left, walk to the cabinet, turn left.
  start: {x: 36.0, y: 1.0, theta: 1.570796}
  path: [g17_-10, g16_-10, g15_-10, g14_-10, g13_-10, g13_-9, g13_-8, g13_-7, g13_-6, g13_-5, g13_-4, g12_-3, g11_-4, g10_-5]
  segments:
  - [0, 4]
  - [4, 11]
  - [11, 13]
  landmarks: [null, cabinet4, null]
- id: office-floor-s3-d12
  text: continue past the staircase, go towards the mailbox.
  start: {x: 10.0, y: 4.0, theta: 3.141593}
  path: [g-9_-7, g-8_-7, g-7_-7, g-7_-6, g-7_-5, g-7_-4, g-7_-3, g-7_-2, g-7_-1, g-7_0, g-7_1, g-7_2, g-7_3, g-7_4, g-7_5,
    g-7_6, g-7_7, g-7_8, g-7_7, g-7_6, g-7_5, g-7_4, g-7_3, g-7_2, g-7_1, g-6_0, g-5_0]
  segments:
  - [0, 17]
  - [17, 26]
  landmarks: [stairs2, mailbox1]
- id: office-floor-s3-d13
  text: turn left.
  start: {x: 3.0, y: 7.0, theta: 1.570796}
  path: [g-16_-4, g-17_-4, g-18_-4, g-19_-4]
  segments:
  - [0, 3]
  landmarks: [null]
- id: office-floor-s3-d14
  text: walk straight to the mailbox, go to the whiteboard.
  start: {x: 0.0, y: 0.0, theta: 1.570796}
  path: [g-19_-11, g-19_-10, g-19_-9, g-19_-8, g-19_-7, g-19_-6, g-19_-5, g-19_-4, g-19_-3, g-18_-2, g-18_-1, g-17_-1, g-16_-1,
    g-15_-1, g-14_-1, g-13_-1, g-12_-1, g-11_-1, g-10_-1, g-9_-1, g-8_-1, g-7_-1, g-6_-1, g-5_0, g-6_-1, g-6_-2, g-6_-3, g-7_-4]
  segments:
  - [0, 23]
  - [23, 27]
  landmarks: [mailbox1, whiteboard1]
- id: office-floor-s3-d15
  text: turn left, turn left.
  start: {x: 36.0, y: 12.0, theta: 0.0}
  path: [g17_1, g17_2, g17_3, g16_3, g15_3]
  segments:
  - [0, 2]
  - [2, 4]
  landmarks: [null, null]
- id: office-floor-s3-d16
  text: walk to the trash, walk to the mailbox.
  start: {x: 8.0, y: 1.0, theta: 1.570796}
  path: [g-11_-10, g-10_-9, g-9_-8, g-8_-7, g-7_-7, g-7_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2, g-6_-1, g-5_-1, g-4_-1, g-3_-1,
    g-2_-1, g-1_-1, g0_-1, g1_-1, g2_-1, g3_0, g2_0, g1_0, g0_0, g-1_0, g-2_0, g-3_0, g-4_0, g-5_0]
  segments:
  - [0, 19]
  - [19, 27]
  landmarks: [trash_can1, mailbox1]
- id: office-floor-s3-d17
  text: walk into the bathroom, walk towards the trash can, go to the kitchen.
  start: {x: 0.0, y: 18.0, theta: 0.0}
  path: [g-19_7, g-19_6, g-19_5, g-19_4, g-19_3, g-18_2, g-17_1, g-17_0, g-16_0, g-15_0, g-14_0, g-13_-1, g-13_-2, g-13_-1,
    g-12_-1, g-11_-1, g-10_-1, g-9_-1, g-8_-1, g-7_-1, g-6_-1, g-5_-1, g-4_-1, g-3_-1, g-2_-1, g-1_-1, g0_-1, g1_-1, g2_-1,
    g3_0, g2_0, g1_0, g0_0, g-1_0, g-2_0, g-3_0, g-4_0, g-5_0, g-6_-1, g-6_-2, g-6_-3, g-6_-4, g-6_-5, g-6_-6, g-7_-7, g-8_-7]
  segments:
  - [0, 12]
  - [12, 29]
  - [29, 45]
  landmarks: [room2, trash_can1, room3]
- id: office-floor-s3-d18
  text: go through the door.
  start: {x: 3.0, y: 16.0, theta: 3.141593}
  path: [g-16_5, g-16_4, g-16_3, g-16_2, g-17_1, g-17_0, g-17_-1]
  segments:
  - [0, 6]
  landmarks: [door8]
- id: office-floor-s3-d19
  text: go straight towards the cabinet.
  start: {x: 20.0, y: 14.0, theta: 0.0}
  path: [g1_3, g2_3, g3_3, g4_3, g5_2, g6_1]
  segments:
  - [0, 5]
  landmarks: [cabinet6]
- id: office-floor-s3-d20
  text: go into the bathroom, go to the mailbox, go to the microwave, walk to the trash, go through the door.
  start: {x: 9.0, y: 15.0, theta: 1.570796}
  path: [g-10_4, g-9_4, g-8_4, g-7_4, g-7_3, g-7_2, g-7_1, g-7_0, g-8_0, g-9_0, g-10_0, g-11_0, g-12_0, g-13_-1, g-13_-2,
    g-13_-1, g-12_-1, g-11_-1, g-10_-1, g-9_-1, g-8_-1, g-7_-1, g-6_-1, g-5_0, g-6_-1, g-6_-2, g-6_-3, g-6_-4, g-6_-5, g-6_-6,
    g-7_-7, g-8_-7, g-8_-8, g-9_-9, g-10_-10, g-11_-11, g-11_-10, g-10_-9, g-9_-8, g-8_-7, g-7_-7, g-7_-6, g-7_-5, g-7_-4,
    g-7_-3, g-7_-2, g-6_-1, g-5_-1, g-4_-1, g-3_-1, g-2_-1, g-1_-1, g0_-1, g1_-1, g2_-1, g3_0, g2_0, g2_1, g2_2]
  segments:
  - [0, 14]
  - [14, 23]
  - [23, 35]
  - [35, 55]
  - [55, 58]
  landmarks: [room2, mailbox1, microwave1, trash_can1, door11]
- id: office-floor-s3-d21
  text: head to the elevator, go to the kitchen.
  start: {x: 14.0, y: 5.0, theta: 1.570796}
  path: [g-5_-6, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-4, g-6_-5, g-6_-6, g-7_-7, g-8_-7]
  segments:
  - [0, 4]
  - [4, 9]
  landmarks: [elevator1, room3]
- id: office-floor-s3-d22
  text: go to the fridge.
  start: {x: 17.0, y: 15.0, theta: 3.141593}
  path: [g-2_4, g-3_5, g-4_6, g-5_7, g-6_7, g-6_6, g-6_5, g-6_4, g-6_3, g-6_2, g-6_1, g-6_0, g-6_-1, g-6_-2, g-6_-3, g-6_-4,
    g-6_-5, g-6_-6, g-7_-7, g-8_-7, g-9_-7, g-10_-8, g-11_-9]
  segments:
  - [0, 22]
  landmarks: [refrigerator1]
- id: office-floor-s3-d23
  text: go through the door, turn left.
  start: {x: 5.0, y: 4.0, theta: 0.0}
  path: [g-14_-7, g-14_-6, g-14_-5, g-14_-4, g-14_-3, g-13_-2, g-13_-1, g-13_0, g-14_0, g-15_0, g-16_0]
  segments:
  - [0, 7]
  - [7, 10]
  landmarks: [door2, null]
- id: office-floor-s3-d24
  text: head to the stair, walk into the bathroom, turn right, go into the office, walk towards the trash.
  start: {x: 31.0, y: 11.0, theta: -1.570796}
  path: [g12_0, g13_0, g14_0, g15_0, g16_0, g17_0, g18_-1, g17_-1, g16_-1, g15_-1, g14_-1, g13_-1, g12_-1, g11_-1, g10_-1,
    g9_-1, g8_-1, g7_-1, g6_-1, g5_-1, g5_-2, g5_-3, g5_-4, g5_-5, g6_-5, g6_-6, g6_-7, g6_-6, g6_-5, g5_-5, g5_-6, g4_-7,
    g3_-7, g4_-7, g4_-6, g4_-5, g4_-4, g4_-3, g4_-2, g4_-1, g3_0]
  segments:
  - [0, 6]
  - [6, 24]
  - [24, 26]
  - [26, 32]
  - [32, 40]
  landmarks: [stairs1, room6, null, room5, trash_can1]
