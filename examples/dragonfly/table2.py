#!/usr/bin/env python3
"""Combines the four Dragonfly campaign summaries into the paper's Table 2: percent of cases
meeting each Table 1 requirement, per scenario, as markdown.
Usage: table2.py OUT_DIR   (reads OUT_DIR/<scenario>/summary.json, writes OUT_DIR/table2.md)
"""
import json
import os
import sys

SCENARIOS = [("mpv_primary", "MPV Primary"), ("mpv_backup", "MPV Backup"),
             ("cbe_primary", "CBE Primary"), ("cbe_backup", "CBE Backup")]
ROWS = [  # (metric, requirement text as in the campaign) -> the paper's row name
    ("peak_entry_load", "< 12 gee", "Peak Entry Load"),
    ("peak_heat_rate", "< 310 W/cm^2", "Max Peak Heat Rate"),
    ("drogue_opening_load", "< 32 kN", "Peak Drogue Opening Load"),
    ("aoa_at_drogue_deploy", "< 15 deg", "Total AoA @ Drogue Chute Deploy"),
    ("time_to_mach_1p4", "< 10 s", "Time to Mach 1.4"),
    ("main_deploy_altitude", ">= 4000 m", "Low Altitude @ Main Deploy"),
    ("main_deploy_altitude", "<= 6000 m", "High Altitude @ Main Deploy"),
    ("release_altitude", "> 800 m", "Altitude @ Lander Release"),
    ("release_down_velocity", "< 2.9 m/s", "Down Velocity @ Lander Release"),
    ("descent_time", "< 150 min", "Total Descent Time from Atm interface"),
]


def main():
    out = sys.argv[1]
    sums = {}
    for key, _ in SCENARIOS:
        with open(os.path.join(out, key, "summary.json")) as f:
            sums[key] = json.load(f)
    lines = ["| Performance Metric | requirement | " + " | ".join(n for _, n in SCENARIOS) + " |",
             "|---|---|" + "---|" * len(SCENARIOS)]
    for metric, text, name in ROWS:
        cells = []
        for key, _ in SCENARIOS:
            req = [r for r in sums[key]["requirements"]
                   if r["metric"] == metric and r["requirement"] == text]
            cells.append(f"{req[0]['percent_meeting']:.1f}%" if req else "—")
        lines.append(f"| {name} | {text} | " + " | ".join(cells) + " |")
    runs = ", ".join(f"{n}: {sums[k]['cases']} cases ({', '.join(f'{c} {s}' for s, c in sums[k]['status'].items())})"
                     for k, n in SCENARIOS)
    lines.append("")
    lines.append(f"Cases: {runs}.")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "table2.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
