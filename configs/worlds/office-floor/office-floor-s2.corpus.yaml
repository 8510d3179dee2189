world: office-floor-s2.yaml
directions:
- id: office-floor-s2-d1
  text: go to the kitchen, turn left.
  start: {x: 14.0, y: 13.0, theta: 0.0}
  path: [g3_2, g4_2, g5_2, g5_1, g6_1, g7_1, g8_1, g9_1, g10_1, g11_1, g12_1, g13_1, g14_1, g15_1, g16_1, g17_1, g18_1, g19_1,
    g20_1, g21_1, g22_1, g22_2, g21_2, g20_2]
  segments:
  - [0, 21]
  - [21, 23]
  landmarks: [room12, null]
- id: office-floor-s2-d2
  text: turn left, turn left.
  start: {x: 30.0, y: 19.0, theta: 1.570796}
  path: [g19_8, g18_8, g17_8, g16_8, g16_7, g16_6, g16_5, g16_4]
  segments:
  - [0, 3]
  - [3, 7]
  landmarks: [null, null]
- id: office-floor-s2-d3
  text: head to the stair, go through the door.
  start: {x: 19.0, y: 15.0, theta: -1.570796}
  path: [g8_4, g9_4, g10_4, g11_3, g12_2, g12_1, g13_0, g14_0, g14_-1, g14_-2, g14_-3, g14_-4, g14_-5, g14_-6, g14_-7, g15_-8,
    g15_-7, g15_-6, g14_-5, g13_-5, g12_-5]
  segments:
  - [0, 15]
  - [15, 20]
  landmarks: [stairs1, door5]
- id: office-floor-s2-d4
  text: turn left towards the microwave.
  start: {x: 35.0, y: 6.0, theta: 0.0}
  path: [g24_-5, g24_-4, g24_-3, g24_-2, g25_-1, g25_0, g24_0, g23_0, g22_1, g22_2, g22_3, g22_4, g22_5, g22_6, g21_7, g20_8]
  segments:
  - [0, 15]
  landmarks: [microwave1]
- id: office-floor-s2-d5
  text: turn left, turn left, turn left to the stair, go to the elevator.
  start: {x: 29.0, y: 4.0, theta: 3.141593}
  path: [g18_-7, g18_-8, g18_-9, g18_-10, g19_-10, g20_-10, g21_-10, g22_-10, g22_-9, g22_-8, g22_-7, g22_-6, g22_-5, g22_-4,
    g21_-3, g20_-2, g20_-1, g20_0, g19_0, g18_0, g17_0, g16_0, g15_0, g15_-1, g15_-2, g15_-3, g15_-4, g15_-5, g15_-6, g15_-7,
    g15_-8, g15_-7, g15_-6, g15_-5, g15_-4, g15_-3, g15_-2, g15_-1, g15_0, g15_1, g15_2, g14_3]
  segments:
  - [0, 3]
  - [3, 7]
  - [7, 30]
  - [30, 41]
  landmarks: [null, null, stairs1, elevator1]
- id: office-floor-s2-d6
  text: go into the office, continue past the copier, go to the whiteboard.
  start: {x: 28.0, y: 11.0, theta: 0.0}
  path: [g17_0, g18_0, g19_0, g20_0, g20_-1, g20_0, g19_0, g18_0, g17_0, g16_0, g15_1, g15_2, g14_3, g14_4, g14_5, g14_6,
    g14_7, g14_8, g14_9, g14_10, g14_9, g14_8, g14_7, g14_6, g14_5, g15_4, g16_4, g17_5, g17_6]
  segments:
  - [0, 4]
  - [4, 19]
  - [19, 28]
  landmarks: [room6, copier1, whiteboard6]
- id: office-floor-s2-d7
  text: go to the photocopier, walk to the trashcan, go towards the door after the tank.
  start: {x: 28.0, y: 7.0, theta: 0.0}
  path: [g17_-4, g18_-3, g19_-2, g20_-1, g20_0, g19_0, g18_1, g17_1, g16_1, g15_1, g15_2, g15_3, g15_4, g15_5, g15_6, g14_7,
    g14_6, g14_5, g14_4, g14_3, g14_2, g15_1, g16_1, g17_0, g18_0, g19_0, g18_0, g17_0, g16_0, g15_0, g14_0, g13_0, g12_0,
    g11_0, g10_0, g9_0, g8_0, g7_0, g6_0, g5_0, g4_0, g3_0, g2_1, g1_1, g0_1, g-1_1, g-2_1, g-3_1, g-4_0]
  segments:
  - [0, 15]
  - [15, 25]
  - [25, 48]
  landmarks: [copier1, trash_can1, door2]
- id: office-floor-s2-d8
  text: walk to the tank, go to the phone, go to the kitchen.
  start: {x: 12.0, y: 4.0, theta: -1.570796}
  path: [g1_-7, g1_-6, g1_-5, g1_-4, g1_-3, g1_-2, g1_-1, g1_0, g2_1, g3_1, g4_1, g5_1, g6_1, g7_1, g8_1, g9_1, g10_1, g11_1,
    g12_1, g13_1, g14_1, g14_2, g14_3, g14_4, g14_5, g14_6, g14_7, g14_8, g14_9, g14_8, g14_7, g14_6, g14_5, g14_4, g14_3,
    g14_2, g15_1, g16_1, g17_1, g18_1, g19_1, g20_1, g21_1, g22_1, g22_2]
  segments:
  - [0, 8]
  - [8, 28]
  - [28, 44]
  landmarks: [tank1, phone1, room12]
- id: office-floor-s2-d9
  text: go straight to the intersection, walk straight to the cabinet, turn left, walk towards the photocopier, go towards
    the tank.
  start: {x: 14.0, y: 0.0, theta: 1.570796}
  path: [g3_-11, g3_-10, g3_-9, g3_-8, g3_-7, g3_-6, g3_-5, g2_-4, g1_-3, g1_-2, g1_-1, g1_0, g0_0, g-1_0, g-2_0, g-3_0, g-4_0,
    g-4_-1, g-4_-2, g-4_-3, g-4_-4, g-5_-5, g-6_-6, g-5_-7, g-4_-8, g-4_-7, g-4_-6, g-4_-5, g-4_-4, g-4_-3, g-4_-2, g-4_-1,
    g-4_0, g-5_0, g-6_0, g-7_0, g-8_0, g-9_0, g-10_0, g-10_-1, g-10_-2, g-10_-3, g-9_-4, g-9_-3, g-9_-2, g-10_-1, g-10_0,
    g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0, g0_0, g1_0, g2_1]
  segments:
  - [0, 14]
  - [14, 22]
  - [22, 24]
  - [24, 42]
  - [42, 58]
  landmarks: [intersection1, cabinet1, null, copier2, tank1]
- id: office-floor-s2-d10
  text: walk towards the tank.
  start: {x: 20.0, y: 1.0, theta: -1.570796}
  path: [g9_-10, g9_-9, g9_-8, g9_-7, g9_-6, g9_-5, g9_-4, g8_-3, g7_-2, g7_-1, g7_0, g6_0, g5_0, g4_0, g3_0, g2_1]
  segments:
  - [0, 15]
  landmarks: [tank1]
- id: office-floor-s2-d11
  text: go towards the refrigerator, go towards the microwave, go towards the mailbox, head to the table, go through the door.
  start: {x: 20.0, y: 10.0, theta: 3.141593}
  path: [g9_-1, g8_-1, g7_-1, g7_0, g8_0, g9_0, g10_0, g11_0, g12_0, g13_0, g14_0, g15_0, g16_0, g17_0, g18_0, g19_0, g20_0,
    g21_0, g22_1, g22_2, g22_3, g22_4, g21_5, g21_6, g21_7, g20_8, g20_7, g20_6, g20_5, g20_4, g21_3, g22_2, g22_1, g23_1,
    g22_1, g22_2, g22_3, g23_4, g23_3, g22_2, g22_1, g22_0]
  segments:
  - [0, 22]
  - [22, 25]
  - [25, 33]
  - [33, 37]
  - [37, 41]
  landmarks: [refrigerator1, microwave1, mailbox1, table6, door12]
- id: office-floor-s2-d12
  text: go towards the door after the tank, head to the desk.
  start: {x: 11.0, y: 16.0, theta: -1.570796}
  path: [g0_5, g1_5, g2_5, g3_4, g4_3, g5_2, g5_1, g4_1, g3_1, g2_1, g1_1, g0_1, g-1_1, g-2_1, g-3_1, g-4_0, g-4_-1, g-5_-2,
    g-6_-3]
  segments:
  - [0, 15]
  - [15, 18]
  landmarks: [door2, desk1]
- id: office-floor-s2-d13
  text: go through the door, walk towards the door after the trash.
  start: {x: 12.0, y: 15.0, theta: 1.570796}
  path: [g1_4, g2_4, g3_4, g4_3, g5_2, g5_1, g5_0, g6_0, g7_0, g8_0, g9_0, g10_0, g11_0, g12_0, g13_0, g14_0, g15_0, g16_0,
    g17_0, g18_0, g19_0, g20_0]
  segments:
  - [0, 6]
  - [6, 21]
  landmarks: [door9, door6]
- id: office-floor-s2-d14
  text: go through the door, walk towards the door after the tank, go to the fridge, go through the door.
  start: {x: 5.0, y: 21.0, theta: 0.0}
  path: [g-6_10, g-5_10, g-4_10, g-3_9, g-2_9, g-1_9, g-1_8, g-1_7, g-1_6, g-1_5, g-1_4, g-1_3, g-1_2, g-1_1, g0_1, g1_1,
    g2_1, g3_1, g4_1, g5_1, g6_1, g7_1, g8_1, g9_1, g10_1, g11_1, g12_1, g13_1, g14_1, g15_1, g16_1, g17_1, g18_1, g19_1,
    g20_1, g21_1, g22_1, g22_2, g22_3, g22_4, g21_5, g21_4, g21_3, g22_2, g22_1, g22_0]
  segments:
  - [0, 5]
  - [5, 19]
  - [19, 40]
  - [40, 45]
  landmarks: [door8, door9, refrigerator1, door12]
- id: office-floor-s2-d15
  text: walk past the desk, turn right towards the phone, go through the door.
  start: {x: 30.0, y: 1.0, theta: 1.570796}
  path: [g19_-10, g19_-9, g19_-8, g19_-7, g18_-6, g17_-5, g16_-4, g16_-3, g16_-2, g16_-1, g17_-1, g18_-1, g19_-1, g20_-1,
    g20_0, g19_0, g18_0, g17_0, g16_0, g15_1, g15_2, g15_3, g15_4, g15_5, g15_6, g15_7, g15_8, g14_9, g14_8, g14_7, g14_6,
    g14_5, g15_4, g16_4, g17_4]
  segments:
  - [0, 9]
  - [9, 27]
  - [27, 34]
  landmarks: [desk3, phone1, door11]
- id: office-floor-s2-d16
  text: turn left to the whiteboard.
  start: {x: 34.0, y: 9.0, theta: -1.570796}
  path: [g23_-2, g24_-2, g25_-1, g25_0, g24_0, g23_0, g22_0, g21_0]
  segments:
  - [0, 7]
  landmarks: [whiteboard2]
- id: office-floor-s2-d17
  text: walk to the microwave, walk towards the phone.
  start: {x: 31.0, y: 5.0, theta: 3.141593}
  path: [g20_-6, g20_-5, g20_-4, g20_-3, g20_-2, g20_-1, g20_0, g21_0, g22_1, g22_2, g22_3, g22_4, g22_5, g22_6, g21_7, g20_8,
    g20_7, g20_6, g20_5, g20_4, g21_3, g22_2, g22_1, g21_1, g20_1, g19_1, g18_1, g17_1, g16_1, g15_1, g15_2, g14_3, g14_4,
    g14_5, g14_6, g14_7, g14_8, g14_9]
  segments:
  - [0, 15]
  - [15, 37]
  landmarks: [microwave1, phone1]
- id: office-floor-s2-d18
  text: turn right, turn right.
  start: {x: 33.0, y: 14.0, theta: -1.570796}
  path: [g22_3, g21_3, g20_3, g20_4, g20_5]
  segments:
  - [0, 2]
  - [2, 4]
  landmarks: [null, null]
- id: office-floor-s2-d19
  text: walk to the trash can, go to the microwave.
  start: {x: 19.0, y: 18.0, theta: 1.570796}
  path: [g8_7, g8_6, g9_5, g10_4, g11_3, g12_2, g12_1, g13_1, g14_1, g15_1, g16_1, g17_1, g18_1, g19_0, g20_0, g21_0, g22_1,
    g22_2, g21_3, g20_4, g20_5, g20_6, g20_7, g20_8]
  segments:
  - [0, 13]
  - [13, 23]
  landmarks: [trash_can1, microwave1]
- id: office-floor-s2-d20
  text: head to the cabinet, go through the door.
  start: {x: 36.0, y: 21.0, theta: 3.141593}
  path: [g25_10, g25_9, g25_8, g25_7, g25_6, g25_5, g25_4, g26_3, g27_2, g26_2, g26_1, g26_0]
  segments:
  - [0, 8]
  - [8, 11]
  landmarks: [cabinet6, door13]
- id: office-floor-s2-d21
  text: turn left to the whiteboard, walk towards the microwave.
  start: {x: 31.0, y: 8.0, theta: 0.0}
  path: [g20_-3, g20_-2, g20_-1, g20_0, g21_0, g22_1, g22_2, g22_3, g22_4, g21_5, g20_6, g20_7, g20_8]
  segments:
  - [0, 4]
  - [4, 12]
  landmarks: [whiteboard2, microwave1]
- id: office-floor-s2-d22
  text: go straight towards the elevator.
  start: {x: 26.0, y: 4.0, theta: 1.570796}
  path: [g15_-7, g15_-6, g15_-5, g15_-4, g15_-3, g15_-2, g15_-1, g15_0, g15_1, g15_2, g14_3]
  segments:
  - [0, 10]
  landmarks: [elevator1]
- id: office-floor-s2-d23
  text: go to the bathroom, go to the door after the tank.
  start: {x: 2.0, y: 11.0, theta: 3.141593}
  path: [g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0, g0_0, g1_0, g1_-1, g1_0, g2_1, g3_1, g4_1, g5_1]
  segments:
  - [0, 11]
  - [11, 16]
  landmarks: [room3, door9]
- id: office-floor-s2-d24
  text: go to the microwave, walk towards the phone, go through the door.
  start: {x: 25.0, y: 15.0, theta: 0.0}
  path: [g14_4, g14_3, g14_2, g15_1, g16_1, g17_1, g18_1, g19_1, g20_1, g21_1, g22_1, g22_2, g22_3, g22_4, g22_5, g22_6, g21_7,
    g20_8, g20_7, g20_6, g20_5, g20_4, g21_3, g22_2, g22_1, g21_1, g20_1, g19_1, g18_1, g17_1, g16_1, g15_1, g15_2, g14_3,
    g14_4, g14_5, g14_6, g14_7, g14_8, g14_9, g14_8, g14_7, g14_6, g14_5, g15_4, g16_4, g17_4]
  segments:
  - [0, 17]
  - [17, 39]
  - [39, 46]
  landmarks: [microwave1, phone1, door11]
