world: office-floor-s6.yaml
directions:
- id: office-floor-s6-d1
  text: turn left, go towards the stair.
  start: {x: 15.0, y: 5.0, theta: 3.141593}
  path: [g0_-4, g0_-5, g0_-6, g0_-7, g0_-8, g0_-7, g0_-6, g0_-5, g0_-4, g0_-3, g1_-3, g2_-3, g3_-3, g4_-3, g5_-3, g6_-3, g7_-2]
  segments:
  - [0, 4]
  - [4, 16]
  landmarks: [null, stairs1]
- id: office-floor-s6-d2
  text: walk towards the cabinets, walk into the lounge, walk to the elevator, head to the refrigerator.
  start: {x: 1.0, y: 4.0, theta: 3.141593}
  path: [g-14_-5, g-13_-5, g-12_-5, g-11_-5, g-10_-5, g-9_-6, g-9_-5, g-10_-4, g-10_-3, g-9_-3, g-8_-3, g-7_-3, g-6_-3, g-5_-2,
    g-4_-2, g-3_-2, g-2_-2, g-1_-2, g-1_-1, g-1_0, g-1_1, g-1_2, g-1_3, g-2_3, g-1_3, g-1_4, g-1_5, g-1_6, g-1_7, g-1_8, g-1_9,
    g-1_10, g-1_11, g-1_12, g0_13, g0_12, g0_11, g0_10, g0_9, g0_8, g-1_7, g-2_7, g-3_7, g-4_7, g-5_7, g-6_7, g-7_7, g-8_7,
    g-9_7, g-10_7, g-11_7, g-11_8, g-10_8, g-9_8]
  segments:
  - [0, 5]
  - [5, 23]
  - [23, 34]
  - [34, 53]
  landmarks: [cabinet2, room7, elevator2, refrigerator1]
- id: office-floor-s6-d3
  text: walk to the door after the phone.
  start: {x: 16.0, y: 14.0, theta: 0.0}
  path: [g1_5, g2_5, g3_5, g4_5, g5_5, g6_5, g6_6, g5_6, g4_6, g3_6, g2_6, g1_6, g0_7, g0_8, g0_9, g0_10, g0_11]
  segments:
  - [0, 16]
  landmarks: [door12]
- id: office-floor-s6-d4
  text: head to the mailbox, head to the table, go towards the stair.
  start: {x: 23.0, y: 3.0, theta: 1.570796}
  path: [g8_-6, g9_-6, g9_-5, g9_-4, g9_-3, g8_-3, g7_-3, g6_-3, g5_-3, g4_-3, g3_-3, g2_-3, g1_-3, g0_-2, g0_-1, g0_0, g0_1,
    g0_2, g0_3, g-1_4, g-1_3, g-2_3, g-3_3, g-4_3, g-3_3, g-2_3, g-1_3, g-1_2, g-1_1, g-1_0, g-1_-1, g0_-2, g1_-2, g2_-2,
    g3_-2, g4_-2, g5_-2, g6_-2, g7_-2]
  segments:
  - [0, 19]
  - [19, 23]
  - [23, 38]
  landmarks: [mailbox1, table3, stairs1]
- id: office-floor-s6-d5
  text: walk into the bathroom, turn right, turn left.
  start: {x: 6.0, y: 15.0, theta: 1.570796}
  path: [g-9_6, g-8_6, g-7_6, g-6_6, g-5_6, g-4_6, g-3_6, g-2_6, g-1_6, g0_6, g1_6, g2_6, g3_6, g4_6, g5_6, g6_6, g7_6, g8_7,
    g8_8, g9_8, g10_8, g11_8, g11_9, g11_10]
  segments:
  - [0, 18]
  - [18, 21]
  - [21, 23]
  landmarks: [room13, null, null]
- id: office-floor-s6-d6
  text: turn left, go to the lounge, walk past the table, go through the door, go to the bathroom.
  start: {x: 10.0, y: 2.0, theta: 1.570796}
  path: [g-5_-7, g-6_-7, g-7_-7, g-8_-7, g-7_-7, g-6_-7, g-5_-7, g-4_-7, g-3_-6, g-2_-5, g-1_-5, g-1_-4, g-1_-3, g-1_-2, g-1_-1,
    g-1_0, g-1_1, g-1_2, g-1_3, g-2_3, g-3_3, g-4_3, g-5_3, g-6_3, g-7_3, g-6_3, g-5_3, g-4_3, g-3_3, g-2_3, g-1_3, g0_3,
    g0_4, g0_5, g0_6, g1_6, g2_6, g3_6, g4_6, g5_6, g6_6, g7_6, g8_7, g8_8]
  segments:
  - [0, 3]
  - [3, 19]
  - [19, 24]
  - [24, 31]
  - [31, 43]
  landmarks: [null, room7, table3, door7, room13]
- id: office-floor-s6-d7
  text: go to the staircase, go through the door near the phone.
  start: {x: 14.0, y: 13.0, theta: -1.570796}
  path: [g-1_4, g-1_3, g-1_2, g-1_1, g-1_0, g-1_-1, g0_-2, g1_-2, g2_-2, g3_-2, g4_-2, g5_-2, g6_-2, g7_-2, g6_-2, g5_-2,
    g4_-2, g3_-2, g2_-2, g1_-2, g0_-2, g0_-1, g0_0, g0_1, g0_2, g0_3, g0_4, g0_5, g0_6, g0_7, g0_8, g0_9, g0_10, g0_11, g1_11,
    g2_11]
  segments:
  - [0, 13]
  - [13, 35]
  landmarks: [stairs1, door12]
- id: office-floor-s6-d8
  text: go through the door, go to the lounge, turn left.
  start: {x: 0.0, y: 16.0, theta: -1.570796}
  path: [g-15_7, g-14_7, g-13_7, g-12_7, g-11_7, g-11_8, g-11_9, g-11_8, g-11_7, g-10_7, g-9_7, g-8_7, g-7_7, g-6_7, g-5_7,
    g-4_7, g-3_7, g-2_7, g-1_6, g-1_5, g-1_4, g-1_3, g-2_3, g-2_2, g-2_1]
  segments:
  - [0, 6]
  - [6, 22]
  - [22, 24]
  landmarks: [door10, room7, null]
- id: office-floor-s6-d9
  text: walk towards the staircase, walk past the trash, walk into the bathroom, turn right, go through the door.
  start: {x: 9.0, y: 9.0, theta: 3.141593}
  path: [g-6_0, g-5_0, g-4_1, g-3_2, g-2_3, g-1_3, g-1_2, g-1_1, g-1_0, g-1_-1, g0_-2, g1_-2, g2_-2, g3_-2, g4_-2, g5_-2,
    g6_-2, g7_-2, g6_-2, g5_-2, g4_-2, g3_-2, g2_-2, g1_-2, g0_-2, g-1_-2, g-2_-2, g-3_-2, g-4_-2, g-3_-2, g-2_-2, g-1_-2,
    g-1_-1, g-1_0, g-1_1, g-1_2, g-1_3, g-1_4, g-1_5, g0_6, g1_6, g2_6, g3_6, g4_6, g5_6, g6_6, g7_6, g8_7, g8_8, g9_8, g10_8,
    g9_8, g8_8, g8_7, g8_6]
  segments:
  - [0, 17]
  - [17, 28]
  - [28, 48]
  - [48, 50]
  - [50, 54]
  landmarks: [stairs1, trash_can2, room13, null, door13]
- id: office-floor-s6-d10
  text: go towards the desk, turn right, go through the door.
  start: {x: 26.0, y: 13.0, theta: 0.0}
  path: [g11_4, g12_4, g13_4, g14_4, g15_4, g15_3, g15_2, g15_1, g15_0, g16_0, g17_-1, g17_-2, g17_-3]
  segments:
  - [0, 4]
  - [4, 8]
  - [8, 12]
  landmarks: [desk6, null, door9]
- id: office-floor-s6-d11
  text: turn left, go to the door after the phone, go past the stairs, walk to the trash.
  start: {x: 22.0, y: 9.0, theta: 1.570796}
  path: [g7_0, g6_0, g5_0, g5_1, g5_2, g5_3, g5_4, g6_5, g6_6, g5_6, g4_7, g3_7, g2_7, g1_7, g0_7, g0_8, g0_9, g0_10, g0_11,
    g0_10, g0_9, g0_8, g0_7, g0_6, g0_5, g0_4, g0_3, g0_2, g0_1, g0_0, g0_-1, g0_-2, g1_-2, g2_-2, g3_-2, g4_-2, g5_-2, g6_-2,
    g7_-2, g8_-2, g9_-2, g10_-2, g9_-2, g8_-2, g7_-2, g6_-2, g5_-2, g4_-2, g3_-2, g2_-2, g1_-2, g0_-2, g-1_-2, g-2_-2]
  segments:
  - [0, 2]
  - [2, 18]
  - [18, 41]
  - [41, 53]
  landmarks: [null, door12, stairs1, trash_can2]
- id: office-floor-s6-d12
  text: turn left, walk to the trashcan.
  start: {x: 5.0, y: 4.0, theta: 1.570796}
  path: [g-10_-5, g-11_-5, g-12_-5, g-13_-5, g-12_-5, g-11_-5, g-10_-4, g-10_-3, g-9_-3, g-8_-3]
  segments:
  - [0, 3]
  - [3, 9]
  landmarks: [null, trash_can1]
- id: office-floor-s6-d13
  text: go through the door, go past the fountain, continue past the mailbox, go towards the table, turn right.
  start: {x: 30.0, y: 15.0, theta: 3.141593}
  path: [g15_6, g15_7, g15_8, g15_9, g15_8, g15_7, g14_7, g13_7, g12_7, g11_7, g10_6, g9_5, g9_4, g9_3, g9_2, g9_1, g9_0,
    g9_-1, g9_-2, g8_-3, g7_-3, g6_-3, g5_-3, g4_-3, g3_-3, g2_-3, g1_-3, g0_-2, g0_-1, g0_0, g0_1, g-1_2, g-1_3, g-1_4, g-1_5,
    g-1_6, g-1_5, g-1_4, g-1_3, g-2_3, g-3_3, g-4_3, g-4_4, g-4_5]
  segments:
  - [0, 3]
  - [3, 23]
  - [23, 35]
  - [35, 41]
  - [41, 43]
  landmarks: [door14, water_fountain2, mailbox1, table3, null]
- id: office-floor-s6-d14
  text: go to the kitchen, go to the elevator.
  start: {x: 24.0, y: 19.0, theta: 0.0}
  path: [g9_10, g9_9, g8_8, g8_7, g7_7, g6_7, g5_7, g4_7, g3_7, g2_7, g1_7, g0_7, g-1_7, g-2_7, g-3_7, g-4_7, g-5_7, g-6_7,
    g-7_7, g-8_7, g-9_7, g-10_7, g-11_7, g-11_8, g-11_7, g-10_7, g-9_7, g-8_7, g-7_7, g-6_7, g-5_7, g-4_7, g-3_7, g-2_7, g-1_7,
    g-1_8, g-1_9, g-1_10, g-1_11, g-1_12, g0_13]
  segments:
  - [0, 23]
  - [23, 40]
  landmarks: [room10, elevator2]
- id: office-floor-s6-d15
  text: head to the desk, walk towards the phone.
  start: {x: 0.0, y: 21.0, theta: -1.570796}
  path: [g-15_12, g-14_11, g-13_10, g-12_9, g-11_8, g-11_7, g-10_7, g-9_7, g-8_7, g-7_7, g-6_7, g-6_8, g-6_9, g-6_10, g-6_11,
    g-5_12, g-5_11, g-5_10, g-5_9, g-6_8, g-6_7, g-5_7, g-4_7, g-3_7, g-2_7, g-1_7, g-1_8, g0_9]
  segments:
  - [0, 15]
  - [15, 27]
  landmarks: [desk7, phone1]
- id: office-floor-s6-d16
  text: turn right, walk into the bathroom, go to the water fountain, go through the door near the mailbox.
  start: {x: 32.0, y: 3.0, theta: 3.141593}
  path: [g17_-6, g17_-5, g17_-4, g16_-4, g15_-4, g14_-4, g13_-5, g12_-6, g11_-7, g10_-7, g10_-6, g10_-5, g10_-4, g10_-3, g10_-2,
    g10_-1, g10_0, g10_1, g10_2, g10_3, g10_4, g10_5, g9_6, g8_7, g8_8, g8_7, g9_6, g9_5, g9_4, g9_3, g9_2, g9_1, g9_0, g9_-1,
    g9_-2, g8_-2, g7_-3, g6_-3, g5_-3, g4_-3, g3_-3, g2_-3, g1_-3, g0_-2, g-1_-1, g-1_0, g-1_1, g-1_2, g-1_3, g-2_3, g-3_3]
  segments:
  - [0, 2]
  - [2, 24]
  - [24, 36]
  - [36, 50]
  landmarks: [null, room13, water_fountain2, door7]
- id: office-floor-s6-d17
  text: turn right, go straight towards the mailbox, walk towards the door after the phone.
  start: {x: 23.0, y: 7.0, theta: -1.570796}
  path: [g8_-2, g7_-2, g6_-2, g5_-2, g4_-2, g3_-2, g2_-2, g1_-2, g0_-2, g0_-1, g0_0, g0_1, g0_2, g0_3, g-1_4, g-1_5, g-1_6,
    g-1_7, g-1_8, g0_9, g0_10, g0_11]
  segments:
  - [0, 4]
  - [4, 14]
  - [14, 21]
  landmarks: [null, mailbox1, door12]
- id: office-floor-s6-d18
  text: turn right, go towards the table.
  start: {x: 4.0, y: 16.0, theta: -1.570796}
  path: [g-11_7, g-12_7, g-13_7, g-12_7, g-11_7, g-11_8, g-12_8, g-13_9, g-14_10]
  segments:
  - [0, 2]
  - [2, 8]
  landmarks: [null, table4]
- id: office-floor-s6-d19
  text: turn left, walk towards the cabinet, head to the elevator.
  start: {x: 20.0, y: 10.0, theta: 3.141593}
  path: [g5_1, g5_0, g5_-1, g6_-1, g7_-1, g8_0, g8_1, g8_2, g8_3, g7_4, g6_5, g6_6, g5_6, g4_6, g3_6, g2_6, g1_6, g0_7, g0_8,
    g0_9, g0_10, g0_11, g0_12, g0_13]
  segments:
  - [0, 2]
  - [2, 5]
  - [5, 23]
  landmarks: [null, cabinet8, elevator2]
- id: office-floor-s6-d20
  text: go through the door near the mailbox, walk towards the trash, go to the lab.
  start: {x: 25.0, y: 5.0, theta: 3.141593}
  path: [g10_-4, g9_-3, g8_-3, g7_-3, g6_-3, g5_-3, g4_-3, g3_-3, g2_-2, g1_-2, g0_-2, g0_-1, g0_0, g0_1, g0_2, g-1_3, g-2_3,
    g-3_3, g-2_3, g-1_3, g-1_2, g-1_1, g-1_0, g-1_-1, g-1_-2, g-2_-2, g-3_-2, g-4_-2, g-5_-2, g-6_-2, g-7_-2, g-8_-2, g-9_-2,
    g-10_-3, g-10_-4]
  segments:
  - [0, 17]
  - [17, 25]
  - [25, 34]
  landmarks: [door7, trash_can2, room1]
- id: office-floor-s6-d21
  text: head to the fountain, walk into the lounge.
  start: {x: 29.0, y: 21.0, theta: 0.0}
  path: [g14_12, g14_11, g14_10, g14_9, g15_8, g15_7, g14_7, g13_7, g12_6, g11_6, g10_6, g10_5, g10_4, g10_3, g10_2, g10_1,
    g9_0, g9_-1, g9_-2, g8_-2, g7_-3, g6_-3, g5_-3, g4_-3, g3_-3, g2_-3, g1_-3, g0_-2, g-1_-1, g-1_0, g-1_1, g-1_2, g-1_3,
    g-2_3]
  segments:
  - [0, 20]
  - [20, 33]
  landmarks: [water_fountain2, room7]
- id: office-floor-s6-d22
  text: walk towards the phone, go past the whiteboard.
  start: {x: 25.0, y: 20.0, theta: 1.570796}
  path: [g10_11, g10_10, g9_9, g8_8, g8_7, g7_7, g6_7, g5_7, g4_7, g3_7, g2_7, g1_7, g0_7, g0_8, g0_9, g0_10, g0_11, g1_11,
    g2_11, g3_11, g4_11, g5_11, g6_11]
  segments:
  - [0, 14]
  - [14, 22]
  landmarks: [phone1, whiteboard5]
- id: office-floor-s6-d23
  text: turn right, turn right, walk into the conference room.
  start: {x: 24.0, y: 9.0, theta: 0.0}
  path: [g9_0, g9_-1, g9_-2, g9_-3, g8_-3, g7_-3, g6_-3, g5_-3, g4_-3, g3_-3, g2_-3, g1_-3, g0_-2, g0_-1, g0_0, g0_1, g0_2,
    g0_3, g0_4, g0_5, g0_6, g0_7, g0_8, g0_9, g0_10, g0_11, g1_11]
  segments:
  - [0, 3]
  - [3, 7]
  - [7, 26]
  landmarks: [null, null, room12]
- id: office-floor-s6-d24
  text: walk into the lab, turn right, go to the table.
  start: {x: 31.0, y: 11.0, theta: -1.570796}
  path: [g16_2, g16_1, g16_0, g17_-1, g17_-2, g16_-2, g15_-2, g14_-2, g13_-3, g12_-3, g11_-3, g10_-3, g10_-4, g10_-5, g10_-6,
    g10_-7, g11_-7, g11_-8, g11_-9, g12_-9, g13_-9, g14_-8, g15_-7, g16_-6]
  segments:
  - [0, 16]
  - [16, 18]
  - [18, 23]
  landmarks: [room4, null, table2]
