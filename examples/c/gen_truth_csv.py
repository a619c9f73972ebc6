#!/usr/bin/env python3
"""Writes truth.csv for csv_truth.c: a land vehicle at Wuhan that waits 60 s,
accelerates on a raised-cosine ramp to 10 m/s heading 30 deg, cruises and
rolls gently (1 deg, 20 s period). 600 s, one row every 2 s.
Columns are those of the core's CSV truth source (src/truth/source.rs).
Run: python3 gen_truth_csv.py > truth.csv"""
import math

A, F = 6378137.0, 1 / 298.257223563
E2 = F * (2 - F)
LAT0, LON0 = math.radians(30.3947), math.radians(114.3494)
HEAD = math.radians(30.0)
V, T_WAIT, T_RAMP = 10.0, 60.0, 20.0

s0 = math.sin(LAT0)
RM = A * (1 - E2) / (1 - E2 * s0 * s0) ** 1.5
RN = A / math.sqrt(1 - E2 * s0 * s0)


def along(t):
    """Distance (m) and speed (m/s) along the track at t."""
    if t < T_WAIT:
        return 0.0, 0.0
    u = t - T_WAIT
    if u < T_RAMP:
        w = math.pi / T_RAMP
        return 0.5 * V * (u - math.sin(w * u) / w), 0.5 * V * (1 - math.cos(w * u))
    return 0.5 * V * T_RAMP + V * (u - T_RAMP), V


print("time_s,latitude_deg,longitude_deg,height_m,v_east_mps,v_north_mps,v_up_mps,roll_deg,pitch_deg,heading_deg")
for k in range(301):
    t = 2.0 * k
    s, v = along(t)
    lat = LAT0 + s * math.cos(HEAD) / RM
    lon = LON0 + s * math.sin(HEAD) / (RN * math.cos(LAT0))
    roll = 1.0 * math.sin(2 * math.pi * t / 20.0) * (v / V)
    print(f"{t:.1f},{math.degrees(lat):.10f},{math.degrees(lon):.10f},20.0,"
          f"{v * math.sin(HEAD):.6f},{v * math.cos(HEAD):.6f},0.0,{roll:.6f},0.0,30.0")
