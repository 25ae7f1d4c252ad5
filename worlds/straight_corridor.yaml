# A plain test world: a closed start bay, a straight 1.2 m corridor (centre lines) along +x
# from x = 0.5 to 5.5, and a 4 x 4 m room at its end with one table.
name: straight_corridor

walls:
  - {from: [-1.0, 1.5], to: [-1.0, -1.5]}   # back of the start bay
  - {from: [-1.0, 1.5], to: [0.5, 1.5]}
  - {from: [-1.0, -1.5], to: [0.5, -1.5]}
  - {from: [0.5, 1.5], to: [0.5, 0.6]}
  - {from: [0.5, -1.5], to: [0.5, -0.6]}
  - {from: [0.5, 0.6], to: [5.5, 0.6]}      # corridor, left
  - {from: [0.5, -0.6], to: [5.5, -0.6]}    # corridor, right
  - {from: [5.5, 0.6], to: [5.5, 2.0]}      # room
  - {from: [5.5, -0.6], to: [5.5, -2.0]}
  - {from: [5.5, 2.0], to: [9.5, 2.0]}
  - {from: [5.5, -2.0], to: [9.5, -2.0]}
  - {from: [9.5, 2.0], to: [9.5, -2.0]}

cylinders:
  - {center: [8.0, 1.0], radius: 0.1831}

robot:
  start: [0.0, 0.0, 0.0]
