name: hallways-s901
robot: {x: 25.5, y: 6.0, theta: 3.141593}
sensor: {range: 5.0, fov_deg: 120.0}
walls:
- - [-1.0, -1.0]
  - [1.0, -1.0]
- - [15.0, -1.0]
  - [28.0, -1.0]
- - [17.0, 1.0]
  - [20.0, 1.0]
- - [22.0, 1.0]
  - [26.0, 1.0]
- - [1.0, 5.0]
  - [15.0, 5.0]
- - [17.0, 5.0]
  - [20.0, 5.0]
- - [22.0, 5.0]
  - [26.0, 5.0]
- - [1.0, 7.0]
  - [15.0, 7.0]
- - [17.0, 7.0]
  - [20.0, 7.0]
- - [22.0, 7.0]
  - [26.0, 7.0]
- - [1.0, 14.0]
  - [15.0, 14.0]
- - [17.0, 14.0]
  - [20.0, 14.0]
- - [1.0, 16.0]
  - [6.0, 16.0]
- - [8.0, 16.0]
  - [15.0, 16.0]
- - [17.0, 16.0]
  - [20.0, 16.0]
- - [1.0, 23.0]
  - [6.0, 23.0]
- - [17.0, 23.0]
  - [20.0, 23.0]
- - [22.0, 23.0]
  - [26.0, 23.0]
- - [1.0, 25.0]
  - [6.0, 25.0]
- - [17.0, 25.0]
  - [20.0, 25.0]
- - [22.0, 25.0]
  - [28.0, 25.0]
- - [8.0, 30.0]
  - [15.0, 30.0]
- - [17.0, 30.0]
  - [20.0, 30.0]
- - [-1.0, 32.0]
  - [1.0, 32.0]
- - [6.0, 32.0]
  - [22.0, 32.0]
- - [-1.0, -1.0]
  - [-1.0, 32.0]
- - [1.0, -1.0]
  - [1.0, 5.0]
- - [1.0, 7.0]
  - [1.0, 14.0]
- - [1.0, 16.0]
  - [1.0, 23.0]
- - [1.0, 25.0]
  - [1.0, 32.0]
- - [6.0, 16.0]
  - [6.0, 23.0]
- - [6.0, 25.0]
  - [6.0, 32.0]
- - [8.0, 16.0]
  - [8.0, 30.0]
- - [15.0, -1.0]
  - [15.0, 5.0]
- - [15.0, 7.0]
  - [15.0, 14.0]
- - [15.0, 16.0]
  - [15.0, 30.0]
- - [17.0, 1.0]
  - [17.0, 5.0]
- - [17.0, 7.0]
  - [17.0, 14.0]
- - [17.0, 16.0]
  - [17.0, 23.0]
- - [17.0, 25.0]
  - [17.0, 30.0]
- - [20.0, 1.0]
  - [20.0, 5.0]
- - [20.0, 7.0]
  - [20.0, 14.0]
- - [20.0, 16.0]
  - [20.0, 23.0]
- - [20.0, 25.0]
  - [20.0, 30.0]
- - [22.0, 1.0]
  - [22.0, 5.0]
- - [22.0, 7.0]
  - [22.0, 23.0]
- - [22.0, 25.0]
  - [22.0, 32.0]
- - [26.0, 1.0]
  - [26.0, 5.0]
- - [26.0, 7.0]
  - [26.0, 23.0]
- - [28.0, -1.0]
  - [28.0, 25.0]
objects:
- {id: chair1, label: chair, x: -0.55, y: 0.0}
- {id: butterfly_picture1, label: butterfly picture, x: -0.85, y: 6.0}
- {id: bench1, label: bench, x: -0.55, y: 31.0}
- {id: bench2, label: bench, x: 7.55, y: 14.45}
- {id: flower_picture1, label: flower picture, x: 7.0, y: 14.15}
- {id: sofa1, label: sofa, x: 16.55, y: 24.55}
- {id: sailboat_picture1, label: sailboat picture, x: 21.85, y: 15.0}
- {id: chair2, label: chair, x: 20.45, y: 24.55}
- {id: lamp1, label: lamp, x: 21.55, y: 31.55}
- {id: stool1, label: stool, x: 27.55, y: 0.55}
- {id: easel1, label: easel, x: 27.55, y: 5.45}
- {id: door1, label: door, x: -0.85, y: 1.569}
- {id: door2, label: door, x: 0.85, y: 8.826}
- {id: butterfly_picture2, label: butterfly picture, x: 0.85, y: 11.295}
- {id: door3, label: door, x: 2.75, y: 5.15}
- {id: sailboat_picture2, label: sailboat picture, x: 5.112, y: 5.15}
- {id: door4, label: door, x: -0.85, y: 19.909}
- {id: mountain_picture1, label: mountain picture, x: 0.85, y: 17.95}
- {id: door5, label: door, x: 4.423, y: 15.85}
- {id: door6, label: door, x: -0.85, y: 27.322}
- {id: door7, label: door, x: 0.85, y: 28.49}
- {id: eiffel_tower_picture1, label: eiffel tower picture, x: 0.85, y: 26.149}
- {id: door8, label: door, x: 5.07, y: 23.15}
- {id: eiffel_tower_picture2, label: eiffel tower picture, x: 3.765, y: 23.15}
- {id: door9, label: door, x: 11.318, y: 6.85}
- {id: door10, label: door, x: 7.85, y: 21.454}
- {id: door11, label: door, x: 14.335, y: 14.15}
- {id: door12, label: door, x: 9.083, y: 14.15}
- {id: door13, label: door, x: 7.85, y: 27.23}
- {id: door14, label: door, x: 7.85, y: 25.982}
- {id: butterfly_picture3, label: butterfly picture, x: 7.85, y: 28.965}
- {id: horse_picture1, label: horse picture, x: 14.159, y: 31.85}
- {id: horse_picture2, label: horse picture, x: 16.85, y: 2.18}
- {id: door15, label: door, x: 18.507, y: 0.85}
- {id: door16, label: door, x: 16.85, y: 11.477}
- {id: door17, label: door, x: 16.85, y: 12.566}
- {id: door18, label: door, x: 17.845, y: 6.85}
- {id: door19, label: door, x: 19.039, y: 6.85}
- {id: door20, label: door, x: 15.15, y: 21.796}
- {id: flower_picture2, label: flower picture, x: 15.15, y: 19.082}
- {id: door21, label: door, x: 19.363, y: 15.85}
- {id: door22, label: door, x: 17.797, y: 15.85}
- {id: door23, label: door, x: 15.15, y: 25.568}
- {id: eiffel_tower_picture3, label: eiffel tower picture, x: 16.85, y: 27.522}
- {id: door24, label: door, x: 18.058, y: 23.15}
- {id: door25, label: door, x: 21.85, y: 2.707}
- {id: fish_picture1, label: fish picture, x: 21.85, y: 4.288}
- {id: door26, label: door, x: 23.885, y: 0.85}
- {id: door27, label: door, x: 25.399, y: 0.85}
- {id: sailboat_picture3, label: sailboat picture, x: 22.827, y: -0.85}
- {id: door28, label: door, x: 21.85, y: 11.82}
- {id: door29, label: door, x: 20.15, y: 8.24}
- {id: door30, label: door, x: 23.81, y: 6.85}
- {id: butterfly_picture4, label: butterfly picture, x: 22.758, y: 6.85}
- {id: door31, label: door, x: 21.85, y: 21.511}
- {id: butterfly_picture5, label: butterfly picture, x: 27.85, y: 3.306}
- {id: door32, label: door, x: 26.15, y: 9.389}
- {id: door33, label: door, x: 27.85, y: 7.64}
- {id: door34, label: door, x: 27.85, y: 22.456}
- {id: door35, label: door, x: 27.85, y: 17.775}
- {id: flower_picture3, label: flower picture, x: 26.15, y: 18.98}
regions:
- id: hall1
  label: wood floor
  polygon:
  - [-1.0, -1.0]
  - [1.0, -1.0]
  - [1.0, 5.0]
  - [-1.0, 5.0]
- id: hall2
  label: flower carpet
  polygon:
  - [1.0, 5.0]
  - [15.0, 5.0]
  - [15.0, 7.0]
  - [1.0, 7.0]
- id: hall3
  label: wood floor
  polygon:
  - [-1.0, 7.0]
  - [1.0, 7.0]
  - [1.0, 14.0]
  - [-1.0, 14.0]
- id: hall4
  label: yellow tile floor
  polygon:
  - [1.0, 14.0]
  - [6.0, 14.0]
  - [6.0, 16.0]
  - [1.0, 16.0]
- id: hall5
  label: blue tile floor
  polygon:
  - [-1.0, 16.0]
  - [1.0, 16.0]
  - [1.0, 23.0]
  - [-1.0, 23.0]
- id: hall6
  label: concrete floor
  polygon:
  - [1.0, 23.0]
  - [6.0, 23.0]
  - [6.0, 25.0]
  - [1.0, 25.0]
- id: hall7
  label: blue tile floor
  polygon:
  - [-1.0, 25.0]
  - [1.0, 25.0]
  - [1.0, 32.0]
  - [-1.0, 32.0]
- id: hall8
  label: yellow tile floor
  polygon:
  - [8.0, 14.0]
  - [15.0, 14.0]
  - [15.0, 16.0]
  - [8.0, 16.0]
- id: hall9
  label: wood floor
  polygon:
  - [6.0, 16.0]
  - [8.0, 16.0]
  - [8.0, 23.0]
  - [6.0, 23.0]
- id: hall10
  label: wood floor
  polygon:
  - [6.0, 25.0]
  - [8.0, 25.0]
  - [8.0, 30.0]
  - [6.0, 30.0]
- id: hall11
  label: grass carpet
  polygon:
  - [8.0, 30.0]
  - [15.0, 30.0]
  - [15.0, 32.0]
  - [8.0, 32.0]
- id: hall12
  label: brick floor
  polygon:
  - [17.0, -1.0]
  - [20.0, -1.0]
  - [20.0, 1.0]
  - [17.0, 1.0]
- id: hall13
  label: concrete floor
  polygon:
  - [15.0, 1.0]
  - [17.0, 1.0]
  - [17.0, 5.0]
  - [15.0, 5.0]
- id: hall14
  label: flower carpet
  polygon:
  - [17.0, 5.0]
  - [20.0, 5.0]
  - [20.0, 7.0]
  - [17.0, 7.0]
- id: hall15
  label: black stone floor
  polygon:
  - [15.0, 7.0]
  - [17.0, 7.0]
  - [17.0, 14.0]
  - [15.0, 14.0]
- id: hall16
  label: yellow tile floor
  polygon:
  - [17.0, 14.0]
  - [20.0, 14.0]
  - [20.0, 16.0]
  - [17.0, 16.0]
- id: hall17
  label: black stone floor
  polygon:
  - [15.0, 16.0]
  - [17.0, 16.0]
  - [17.0, 23.0]
  - [15.0, 23.0]
- id: hall18
  label: wood floor
  polygon:
  - [17.0, 23.0]
  - [20.0, 23.0]
  - [20.0, 25.0]
  - [17.0, 25.0]
- id: hall19
  label: yellow tile floor
  polygon:
  - [15.0, 25.0]
  - [17.0, 25.0]
  - [17.0, 30.0]
  - [15.0, 30.0]
- id: hall20
  label: grass carpet
  polygon:
  - [17.0, 30.0]
  - [20.0, 30.0]
  - [20.0, 32.0]
  - [17.0, 32.0]
- id: hall21
  label: brick floor
  polygon:
  - [22.0, -1.0]
  - [26.0, -1.0]
  - [26.0, 1.0]
  - [22.0, 1.0]
- id: hall22
  label: blue tile floor
  polygon:
  - [20.0, 1.0]
  - [22.0, 1.0]
  - [22.0, 5.0]
  - [20.0, 5.0]
- id: hall23
  label: flower carpet
  polygon:
  - [22.0, 5.0]
  - [26.0, 5.0]
  - [26.0, 7.0]
  - [22.0, 7.0]
- id: hall24
  label: black stone floor
  polygon:
  - [20.0, 7.0]
  - [22.0, 7.0]
  - [22.0, 14.0]
  - [20.0, 14.0]
- id: hall25
  label: black stone floor
  polygon:
  - [20.0, 16.0]
  - [22.0, 16.0]
  - [22.0, 23.0]
  - [20.0, 23.0]
- id: hall26
  label: wood floor
  polygon:
  - [22.0, 23.0]
  - [26.0, 23.0]
  - [26.0, 25.0]
  - [22.0, 25.0]
- id: hall27
  label: black stone floor
  polygon:
  - [20.0, 25.0]
  - [22.0, 25.0]
  - [22.0, 30.0]
  - [20.0, 30.0]
- id: hall28
  label: wood floor
  polygon:
  - [26.0, 1.0]
  - [28.0, 1.0]
  - [28.0, 5.0]
  - [26.0, 5.0]
- id: hall29
  label: blue tile floor
  polygon:
  - [26.0, 7.0]
  - [28.0, 7.0]
  - [28.0, 23.0]
  - [26.0, 23.0]
- id: intersection1
  label: intersection
  polygon:
  - [-1.0, 5.0]
  - [1.0, 5.0]
  - [1.0, 7.0]
  - [-1.0, 7.0]
- id: intersection2
  label: intersection
  polygon:
  - [-1.0, 14.0]
  - [1.0, 14.0]
  - [1.0, 16.0]
  - [-1.0, 16.0]
- id: intersection3
  label: intersection
  polygon:
  - [-1.0, 23.0]
  - [1.0, 23.0]
  - [1.0, 25.0]
  - [-1.0, 25.0]
- id: intersection4
  label: intersection
  polygon:
  - [6.0, 14.0]
  - [8.0, 14.0]
  - [8.0, 16.0]
  - [6.0, 16.0]
- id: intersection5
  label: intersection
  polygon:
  - [6.0, 23.0]
  - [8.0, 23.0]
  - [8.0, 25.0]
  - [6.0, 25.0]
- id: corner6
  label: corner
  polygon:
  - [6.0, 30.0]
  - [8.0, 30.0]
  - [8.0, 32.0]
  - [6.0, 32.0]
- id: corner7
  label: corner
  polygon:
  - [15.0, -1.0]
  - [17.0, -1.0]
  - [17.0, 1.0]
  - [15.0, 1.0]
- id: intersection8
  label: intersection
  polygon:
  - [15.0, 5.0]
  - [17.0, 5.0]
  - [17.0, 7.0]
  - [15.0, 7.0]
- id: intersection9
  label: intersection
  polygon:
  - [15.0, 14.0]
  - [17.0, 14.0]
  - [17.0, 16.0]
  - [15.0, 16.0]
- id: intersection10
  label: intersection
  polygon:
  - [15.0, 23.0]
  - [17.0, 23.0]
  - [17.0, 25.0]
  - [15.0, 25.0]
- id: intersection11
  label: intersection
  polygon:
  - [15.0, 30.0]
  - [17.0, 30.0]
  - [17.0, 32.0]
  - [15.0, 32.0]
- id: intersection12
  label: intersection
  polygon:
  - [20.0, -1.0]
  - [22.0, -1.0]
  - [22.0, 1.0]
  - [20.0, 1.0]
- id: intersection13
  label: intersection
  polygon:
  - [20.0, 5.0]
  - [22.0, 5.0]
  - [22.0, 7.0]
  - [20.0, 7.0]
- id: intersection14
  label: intersection
  polygon:
  - [20.0, 14.0]
  - [22.0, 14.0]
  - [22.0, 16.0]
  - [20.0, 16.0]
- id: intersection15
  label: intersection
  polygon:
  - [20.0, 23.0]
  - [22.0, 23.0]
  - [22.0, 25.0]
  - [20.0, 25.0]
- id: corner16
  label: corner
  polygon:
  - [20.0, 30.0]
  - [22.0, 30.0]
  - [22.0, 32.0]
  - [20.0, 32.0]
- id: corner17
  label: corner
  polygon:
  - [26.0, -1.0]
  - [28.0, -1.0]
  - [28.0, 1.0]
  - [26.0, 1.0]
- id: intersection18
  label: intersection
  polygon:
  - [26.0, 5.0]
  - [28.0, 5.0]
  - [28.0, 7.0]
  - [26.0, 7.0]
- id: corner19
  label: corner
  polygon:
  - [26.0, 23.0]
  - [28.0, 23.0]
  - [28.0, 25.0]
  - [26.0, 25.0]
places:
  nodes:
    p0_0: [0.0, 0.0]
    p0_1: [0.0, 6.0]
    p0_2: [0.0, 15.0]
    p0_3: [0.0, 24.0]
    p0_4: [0.0, 31.0]
    p1_1: [7.0, 6.0]
    p1_2: [7.0, 15.0]
    p1_3: [7.0, 24.0]
    p1_4: [7.0, 31.0]
    p2_0: [16.0, 0.0]
    p2_1: [16.0, 6.0]
    p2_2: [16.0, 15.0]
    p2_3: [16.0, 24.0]
    p2_4: [16.0, 31.0]
    p3_0: [21.0, 0.0]
    p3_1: [21.0, 6.0]
    p3_2: [21.0, 15.0]
    p3_3: [21.0, 24.0]
    p3_4: [21.0, 31.0]
    p4_0: [27.0, 0.0]
    p4_1: [27.0, 6.0]
    p4_2: [27.0, 15.0]
    p4_3: [27.0, 24.0]
    p0_0n1: [0.0, 1.5]
    p0_0n2: [0.0, 3.0]
    p0_0n3: [0.0, 4.5]
    p0_1n1: [0.0, 7.5]
    p0_1n2: [0.0, 9.0]
    p0_1n3: [0.0, 10.5]
    p0_1n4: [0.0, 12.0]
    p0_1n5: [0.0, 13.5]
    p0_1e1: [1.4, 6.0]
    p0_1e2: [2.8, 6.0]
    p0_1e3: [4.2, 6.0]
    p0_1e4: [5.6, 6.0]
    p0_2n1: [0.0, 16.5]
    p0_2n2: [0.0, 18.0]
    p0_2n3: [0.0, 19.5]
    p0_2n4: [0.0, 21.0]
    p0_2n5: [0.0, 22.5]
    p0_2e1: [1.4, 15.0]
    p0_2e2: [2.8, 15.0]
    p0_2e3: [4.2, 15.0]
    p0_2e4: [5.6, 15.0]
    p0_3n1: [0.0, 25.4]
    p0_3n2: [0.0, 26.8]
    p0_3n3: [0.0, 28.2]
    p0_3n4: [0.0, 29.6]
    p0_3e1: [1.4, 24.0]
    p0_3e2: [2.8, 24.0]
    p0_3e3: [4.2, 24.0]
    p0_3e4: [5.6, 24.0]
    p1_1e1: [8.5, 6.0]
    p1_1e2: [10.0, 6.0]
    p1_1e3: [11.5, 6.0]
    p1_1e4: [13.0, 6.0]
    p1_1e5: [14.5, 6.0]
    p1_2n1: [7.0, 16.5]
    p1_2n2: [7.0, 18.0]
    p1_2n3: [7.0, 19.5]
    p1_2n4: [7.0, 21.0]
    p1_2n5: [7.0, 22.5]
    p1_2e1: [8.5, 15.0]
    p1_2e2: [10.0, 15.0]
    p1_2e3: [11.5, 15.0]
    p1_2e4: [13.0, 15.0]
    p1_2e5: [14.5, 15.0]
    p1_3n1: [7.0, 25.4]
    p1_3n2: [7.0, 26.8]
    p1_3n3: [7.0, 28.2]
    p1_3n4: [7.0, 29.6]
    p1_4e1: [8.5, 31.0]
    p1_4e2: [10.0, 31.0]
    p1_4e3: [11.5, 31.0]
    p1_4e4: [13.0, 31.0]
    p1_4e5: [14.5, 31.0]
    p2_0n1: [16.0, 1.5]
    p2_0n2: [16.0, 3.0]
    p2_0n3: [16.0, 4.5]
    p2_0e1: [17.667, 0.0]
    p2_0e2: [19.333, 0.0]
    p2_1n1: [16.0, 7.5]
    p2_1n2: [16.0, 9.0]
    p2_1n3: [16.0, 10.5]
    p2_1n4: [16.0, 12.0]
    p2_1n5: [16.0, 13.5]
    p2_1e1: [17.667, 6.0]
    p2_1e2: [19.333, 6.0]
    p2_2n1: [16.0, 16.5]
    p2_2n2: [16.0, 18.0]
    p2_2n3: [16.0, 19.5]
    p2_2n4: [16.0, 21.0]
    p2_2n5: [16.0, 22.5]
    p2_2e1: [17.667, 15.0]
    p2_2e2: [19.333, 15.0]
    p2_3n1: [16.0, 25.4]
    p2_3n2: [16.0, 26.8]
    p2_3n3: [16.0, 28.2]
    p2_3n4: [16.0, 29.6]
    p2_3e1: [17.667, 24.0]
    p2_3e2: [19.333, 24.0]
    p2_4e1: [17.667, 31.0]
    p2_4e2: [19.333, 31.0]
    p3_0n1: [21.0, 1.5]
    p3_0n2: [21.0, 3.0]
    p3_0n3: [21.0, 4.5]
    p3_0e1: [22.5, 0.0]
    p3_0e2: [24.0, 0.0]
    p3_0e3: [25.5, 0.0]
    p3_1n1: [21.0, 7.5]
    p3_1n2: [21.0, 9.0]
    p3_1n3: [21.0, 10.5]
    p3_1n4: [21.0, 12.0]
    p3_1n5: [21.0, 13.5]
    p3_1e1: [22.5, 6.0]
    p3_1e2: [24.0, 6.0]
    p3_1e3: [25.5, 6.0]
    p3_2n1: [21.0, 16.5]
    p3_2n2: [21.0, 18.0]
    p3_2n3: [21.0, 19.5]
    p3_2n4: [21.0, 21.0]
    p3_2n5: [21.0, 22.5]
    p3_3n1: [21.0, 25.4]
    p3_3n2: [21.0, 26.8]
    p3_3n3: [21.0, 28.2]
    p3_3n4: [21.0, 29.6]
    p3_3e1: [22.5, 24.0]
    p3_3e2: [24.0, 24.0]
    p3_3e3: [25.5, 24.0]
    p4_0n1: [27.0, 1.5]
    p4_0n2: [27.0, 3.0]
    p4_0n3: [27.0, 4.5]
    p4_1n1: [27.0, 7.5]
    p4_1n2: [27.0, 9.0]
    p4_1n3: [27.0, 10.5]
    p4_1n4: [27.0, 12.0]
    p4_1n5: [27.0, 13.5]
    p4_2n1: [27.0, 16.5]
    p4_2n2: [27.0, 18.0]
    p4_2n3: [27.0, 19.5]
    p4_2n4: [27.0, 21.0]
    p4_2n5: [27.0, 22.5]
  edges:
  - [p0_0, p0_0n1]
  - [p0_0n1, p0_0n2]
  - [p0_0n2, p0_0n3]
  - [p0_0n3, p0_1]
  - [p0_1, p0_1n1]
  - [p0_1n1, p0_1n2]
  - [p0_1n2, p0_1n3]
  - [p0_1n3, p0_1n4]
  - [p0_1n4, p0_1n5]
  - [p0_1n5, p0_2]
  - [p0_1, p0_1e1]
  - [p0_1e1, p0_1e2]
  - [p0_1e2, p0_1e3]
  - [p0_1e3, p0_1e4]
  - [p0_1e4, p1_1]
  - [p0_2, p0_2n1]
  - [p0_2n1, p0_2n2]
  - [p0_2n2, p0_2n3]
  - [p0_2n3, p0_2n4]
  - [p0_2n4, p0_2n5]
  - [p0_2n5, p0_3]
  - [p0_2, p0_2e1]
  - [p0_2e1, p0_2e2]
  - [p0_2e2, p0_2e3]
  - [p0_2e3, p0_2e4]
  - [p0_2e4, p1_2]
  - [p0_3, p0_3n1]
  - [p0_3n1, p0_3n2]
  - [p0_3n2, p0_3n3]
  - [p0_3n3, p0_3n4]
  - [p0_3n4, p0_4]
  - [p0_3, p0_3e1]
  - [p0_3e1, p0_3e2]
  - [p0_3e2, p0_3e3]
  - [p0_3e3, p0_3e4]
  - [p0_3e4, p1_3]
  - [p1_1, p1_1e1]
  - [p1_1e1, p1_1e2]
  - [p1_1e2, p1_1e3]
  - [p1_1e3, p1_1e4]
  - [p1_1e4, p1_1e5]
  - [p1_1e5, p2_1]
  - [p1_2, p1_2n1]
  - [p1_2n1, p1_2n2]
  - [p1_2n2, p1_2n3]
  - [p1_2n3, p1_2n4]
  - [p1_2n4, p1_2n5]
  - [p1_2n5, p1_3]
  - [p1_2, p1_2e1]
  - [p1_2e1, p1_2e2]
  - [p1_2e2, p1_2e3]
  - [p1_2e3, p1_2e4]
  - [p1_2e4, p1_2e5]
  - [p1_2e5, p2_2]
  - [p1_3, p1_3n1]
  - [p1_3n1, p1_3n2]
  - [p1_3n2, p1_3n3]
  - [p1_3n3, p1_3n4]
  - [p1_3n4, p1_4]
  - [p1_4, p1_4e1]
  - [p1_4e1, p1_4e2]
  - [p1_4e2, p1_4e3]
  - [p1_4e3, p1_4e4]
  - [p1_4e4, p1_4e5]
  - [p1_4e5, p2_4]
  - [p2_0, p2_0n1]
  - [p2_0n1, p2_0n2]
  - [p2_0n2, p2_0n3]
  - [p2_0n3, p2_1]
  - [p2_0, p2_0e1]
  - [p2_0e1, p2_0e2]
  - [p2_0e2, p3_0]
  - [p2_1, p2_1n1]
  - [p2_1n1, p2_1n2]
  - [p2_1n2, p2_1n3]
  - [p2_1n3, p2_1n4]
  - [p2_1n4, p2_1n5]
  - [p2_1n5, p2_2]
  - [p2_1, p2_1e1]
  - [p2_1e1, p2_1e2]
  - [p2_1e2, p3_1]
  - [p2_2, p2_2n1]
  - [p2_2n1, p2_2n2]
  - [p2_2n2, p2_2n3]
  - [p2_2n3, p2_2n4]
  - [p2_2n4, p2_2n5]
  - [p2_2n5, p2_3]
  - [p2_2, p2_2e1]
  - [p2_2e1, p2_2e2]
  - [p2_2e2, p3_2]
  - [p2_3, p2_3n1]
  - [p2_3n1, p2_3n2]
  - [p2_3n2, p2_3n3]
  - [p2_3n3, p2_3n4]
  - [p2_3n4, p2_4]
  - [p2_3, p2_3e1]
  - [p2_3e1, p2_3e2]
  - [p2_3e2, p3_3]
  - [p2_4, p2_4e1]
  - [p2_4e1, p2_4e2]
  - [p2_4e2, p3_4]
  - [p3_0, p3_0n1]
  - [p3_0n1, p3_0n2]
  - [p3_0n2, p3_0n3]
  - [p3_0n3, p3_1]
  - [p3_0, p3_0e1]
  - [p3_0e1, p3_0e2]
  - [p3_0e2, p3_0e3]
  - [p3_0e3, p4_0]
  - [p3_1, p3_1n1]
  - [p3_1n1, p3_1n2]
  - [p3_1n2, p3_1n3]
  - [p3_1n3, p3_1n4]
  - [p3_1n4, p3_1n5]
  - [p3_1n5, p3_2]
  - [p3_1, p3_1e1]
  - [p3_1e1, p3_1e2]
  - [p3_1e2, p3_1e3]
  - [p3_1e3, p4_1]
  - [p3_2, p3_2n1]
  - [p3_2n1, p3_2n2]
  - [p3_2n2, p3_2n3]
  - [p3_2n3, p3_2n4]
  - [p3_2n4, p3_2n5]
  - [p3_2n5, p3_3]
  - [p3_3, p3_3n1]
  - [p3_3n1, p3_3n2]
  - [p3_3n2, p3_3n3]
  - [p3_3n3, p3_3n4]
  - [p3_3n4, p3_4]
  - [p3_3, p3_3e1]
  - [p3_3e1, p3_3e2]
  - [p3_3e2, p3_3e3]
  - [p3_3e3, p4_3]
  - [p4_0, p4_0n1]
  - [p4_0n1, p4_0n2]
  - [p4_0n2, p4_0n3]
  - [p4_0n3, p4_1]
  - [p4_1, p4_1n1]
  - [p4_1n1, p4_1n2]
  - [p4_1n2, p4_1n3]
  - [p4_1n3, p4_1n4]
  - [p4_1n4, p4_1n5]
  - [p4_1n5, p4_2]
  - [p4_2, p4_2n1]
  - [p4_2n1, p4_2n2]
  - [p4_2n2, p4_2n3]
  - [p4_2n3, p4_2n4]
  - [p4_2n4, p4_2n5]
  - [p4_2n5, p4_3]
