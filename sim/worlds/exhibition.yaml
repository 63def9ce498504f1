# Exhibition hall with six stands (booths as rectangles) and a dock by the entrance.
# Named stand points are where the robot stops to present a stand. Units: metres, degrees, seconds.
name: exhibition
size: [30, 20]
walls:
  - rect: [[0, 0], [30, 20]]          # hall
  - rect: [[4, 14], [8, 17]]          # stand booths
  - rect: [[13, 14], [17, 17]]
  - rect: [[22, 14], [26, 17]]
  - rect: [[4, 4], [8, 7]]
  - rect: [[13, 4], [17, 7]]
  - rect: [[22, 4], [26, 7]]
doors:
  - {name: entrance, at: [15, 0], width: 2.0}
points:
  - {name: dock, kind: dock, at: [1, 1], heading: 90}
  - {name: stand_robots, kind: stand, at: [6, 13], heading: 90}
  - {name: stand_drones, kind: stand, at: [15, 13], heading: 90}
  - {name: stand_vision, kind: stand, at: [24, 13], heading: 90}
  - {name: stand_speech, kind: stand, at: [6, 8], heading: -90}
  - {name: stand_history, kind: stand, at: [15, 8], heading: -90}
  - {name: stand_petri_nets, kind: stand, at: [24, 8], heading: -90}
  - {name: info_desk, kind: point, at: [15, 2], heading: 90}
people:
  - name: visitor_1
    loop: true
    path:
      - {t: 0, at: [2, 10.5]}
      - {t: 30, at: [28, 10.5]}
      - {t: 60, at: [2, 10.5]}
  - name: visitor_2                   # stops at the drones stand
    path:
      - {t: 0, at: [15, 1.5]}
      - {t: 20, at: [15, 12]}
      - {t: 200, at: [15, 12]}
  - name: guide
    path:
      - {t: 0, at: [25, 11]}
