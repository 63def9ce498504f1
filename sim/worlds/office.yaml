# Office floor: a corridor (y 5..7) with four rooms to the north and three to the south,
# every room reached through a 0.7 m door (the robot is 0.5 m across), one door between
# the two middle north rooms. Units: metres, degrees, seconds.
name: office
size: [20, 12]
walls:
  - rect: [[0, 0], [20, 12]]          # outer walls
  - segment: [[0, 7], [20, 7]]        # corridor, north side
  - segment: [[0, 5], [20, 5]]        # corridor, south side
  - segment: [[5, 7], [5, 12]]        # north rooms A | B | C | D
  - segment: [[10, 7], [10, 12]]
  - segment: [[15, 7], [15, 12]]
  - segment: [[6, 0], [6, 5]]         # south rooms E | F | G
  - segment: [[12, 0], [12, 5]]
doors:
  - {name: door_a, at: [2.5, 7], width: 0.7}
  - {name: door_b, at: [7.5, 7], width: 0.7}
  - {name: door_c, at: [12.5, 7], width: 0.7}
  - {name: door_d, at: [17.5, 7], width: 0.7}
  - {name: door_e, at: [3, 5], width: 0.7}
  - {name: door_f, at: [9, 5], width: 0.7}
  - {name: door_g, at: [16, 5], width: 0.7}
  - {name: door_bc, at: [10, 9.5], width: 0.7}
points:
  - {name: dock, kind: dock, at: [1, 6], heading: 0}
  - {name: corridor_west, kind: patrol, at: [4, 6], heading: 0}
  - {name: corridor_east, kind: patrol, at: [18, 6], heading: 180}
  - {name: room_a, kind: patrol, at: [2.5, 9.5], heading: 90}
  - {name: room_b, kind: patrol, at: [7.5, 9.5], heading: 90}
  - {name: room_c, kind: patrol, at: [12.5, 9.5], heading: 90}
  - {name: room_d, kind: patrol, at: [17.5, 9.5], heading: 90}
  - {name: room_e, kind: patrol, at: [3, 2.5], heading: -90}
  - {name: room_f, kind: patrol, at: [9, 2.5], heading: -90}
  - {name: room_g, kind: patrol, at: [16, 2.5], heading: -90}
  - {name: reception, kind: point, at: [10, 6], heading: 90}
people:
  - name: alice                       # walks the corridor back and forth
    radius: 0.25
    loop: true
    path:
      - {t: 0, at: [6, 6.3]}
      - {t: 12, at: [18, 6.3]}
      - {t: 24, at: [6, 6.3]}
  - name: bob                         # sits in room C
    path:
      - {t: 0, at: [13.5, 10.5]}
intruders:
  - name: intruder                    # comes in at minute 2, crosses room F
    path:
      - {t: 0, at: [11, 1]}
      - {t: 120, at: [11, 1]}
      - {t: 135, at: [7, 4]}
      - {t: 300, at: [7, 4]}
