#!/usr/bin/env python3
"""COLREG figures of a set of runs: the share of first turns to starboard, rule failures per
rule, and how often the own ship manoeuvres for targets it should stand on for.

    vochart simulate SCENARIOS... -o OUT
    scripts/colreg-study.py OUT [--markdown]

Reads OUT/*/summary.json and OUT/*/events.json as `vochart simulate` writes them (the fields
are described in docs/colreg.md) and prints one table.
"""
import argparse
import collections
import json
import pathlib
import sys


def load_runs(folder):
    runs = []
    for summary_file in sorted(pathlib.Path(folder).glob("*/summary.json")):
        events_file = summary_file.with_name("events.json")
        runs.append((json.loads(summary_file.read_text()), json.loads(events_file.read_text())))
    return runs


def study(runs):
    s = collections.Counter()
    checks = collections.Counter()
    fails = collections.Counter()
    by_type = collections.Counter()
    for summary, events in runs:
        s["runs"] += 1
        if events["manoeuvres"]:
            s["runs acting"] += 1
            s["first manoeuvre to starboard"] += events["manoeuvres"][0]["turn"] == "starboard"
        for target in summary["targets"]:
            encounter = target.get("encounter", "none")
            by_type[encounter] += 1
            for check in target.get("colreg", []):
                checks[check["rule"]] += 1
                fails[check["rule"]] += check["verdict"] == "fail"
            first = target.get("first_action")
            turn = None if first is None else (1 if first["turn"] == "starboard" else -1)
            if encounter in ("HO", "CR-GW") and turn is not None:
                s["give-way first actions"] += 1
                s["give-way first actions to starboard"] += turn > 0
            if encounter in ("CR-SO", "OT-SO"):
                s["stand-on targets"] += 1
                s["stand-on targets manoeuvred for"] += turn is not None
                s["stand-on: Rule 17 failed"] += any(
                    c["rule"] == "17" and c["verdict"] == "fail" for c in target["colreg"])
            s["closest below 1.1 R"] += target["min_distance_m"] < 1.1 * target["radius_m"]
            s["targets"] += 1
        route = summary.get("route")
        if route is not None:
            s["runs with a route"] += 1
            s["runs ending within 0.1 NM of the route"] += abs(route["final_cross_track_m"]) <= 185.2
    return s, checks, fails, by_type


def share(part, whole):
    return f"{part}/{whole} ({100.0 * part / whole:.0f} %)" if whole else "–"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+", help="output folders of vochart simulate")
    args = parser.parse_args()
    for folder in args.folders:
        runs = load_runs(folder)
        if not runs:
            sys.exit(f"{folder}: no */summary.json")
        s, checks, fails, by_type = study(runs)
        print(f"## {folder}: {s['runs']} runs, {s['targets']} targets "
              f"({', '.join(f'{k} {v}' for k, v in sorted(by_type.items()))})")
        print(f"- first manoeuvre of a run to starboard: "
              f"{share(s['first manoeuvre to starboard'], s['runs acting'])}")
        print(f"- first action for a HO or CR-GW target to starboard: "
              f"{share(s['give-way first actions to starboard'], s['give-way first actions'])}")
        print(f"- CR-SO/OT-SO targets the own ship manoeuvred for: "
              f"{share(s['stand-on targets manoeuvred for'], s['stand-on targets'])}; "
              f"Rule 17 failed for {s['stand-on: Rule 17 failed']}")
        print(f"- targets passed closer than 1.1 R: {share(s['closest below 1.1 R'], s['targets'])}")
        print(f"- runs ending within 0.1 NM of the route: "
              f"{share(s['runs ending within 0.1 NM of the route'], s['runs with a route'])}")
        print("- rule checks failed: " + ", ".join(
            f"Rule {rule} {share(fails[rule], checks[rule])}"
            for rule in sorted(checks, key=int)))
        print()


if __name__ == "__main__":
    main()
