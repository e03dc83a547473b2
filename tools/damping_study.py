#!/usr/bin/python3
"""A damping study in ten lines (docs/python.md): the rocking response against speed for three wedge
friction forces F per damper (C-1's 2546 lb and +-30 %), run by railcar.study, one figure. From the
repository: PYTHONPATH=build/python tools/damping_study.py; writes out/damping_study.png and the
study's table and summaries in out/damping_study/."""
import matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot as plt; import railcar
grid = {"vehicle.damping.wedge_friction_force_lb": [1782, 2546, 3310], "speed_mph": [14, 15, 16, 17, 17.5, 18, 19, 20, 22]}
table = railcar.study(railcar.grid_cases(grid, duration_s=10, engine="closedform"), out="out/damping_study")
for F, rows in table.groupby("vehicle.damping.wedge_friction_force_lb"):
    plt.plot(rows["speed_mph"], rows["max_roll_pp_deg"], "o-", label=f"F = {F} lb per damper")
plt.xlabel("speed, mph"); plt.ylabel("car-body roll, peak to peak, deg"); plt.title("rocking (closed form): wedge friction")
plt.legend(); plt.grid(True); plt.savefig("out/damping_study.png", dpi=120)
print(table[["vehicle.damping.wedge_friction_force_lb", "speed_mph", "max_roll_pp_deg", "min_wheels_front_left_lb"]].to_string(index=False))
