#!/usr/bin/env python3
"""The time of one picture by stage, from perf's samples, for docs/benchmarks.md.

usage: docs/profile_stages.py PERF.data [more arguments for perf report]
(record it with: perf record -o PERF.data build/profile/tests/fb76_bench
 --benchmark_filter='Picture/fig10/threads:1/scan:1' --benchmark_min_time=3)

Each function's self time is put with the first stage whose pattern its name matches, in the
order below; percent of all samples. Standard library only; runs `perf report`.
"""
import re
import subprocess
import sys

# (stage, pattern of the function names it holds), first match wins.
STAGES = [
    ("the texture filter", r"add_groups|integrate<|integrate_reconstruction|footprint_from|sum_texels"
     r"|columns_under|walked|in_place|add_texture_rows|sample_reconstruction|axis_terms"
     r"|filter_texture|SurfaceTexture|TextureFilter|bilinear"),
    ("the reflection", r"atan2|acos|Environment|reflected|__atan|asin"),
    ("Newton (scan and leaves)", r"solve_groups|ScanLanes|newton|scan_centres|PowerNet|NetHull"),
    ("the subdivision", r"Subdivider::visit|split|project_net|net_ranges|lengths|shape|flush_leaves"
     r"|subdivide|polygon_lengths|CubicBasis|screen_patch_entry"),
    ("the surface's frames", r"frames_from|BezierPatch|patch_frames|to_viewer|surface_sample|normal_in"
     r"|frames_for|world"),
    ("the shading and the store", r"_Function_handler|shade|intensity_as|intensity_in|pow|forecast"
     r"|store|Placement|FragmentList"),
    ("the bus", r"FrameBufferDevice|FrameBufferDriver|Unibus|pixel_address|display_words|Film"
     r"|memset|memcpy|Memory"),
]


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    report = subprocess.run(
        ["perf", "report", "-i", sys.argv[1], "--no-children", "--sort", "symbol",
         "--percentage", "relative"] + sys.argv[2:],
        capture_output=True, text=True, check=True).stdout
    totals = {}
    for line in report.splitlines():
        m = re.match(r"\s*([\d.]+)%\s+\[[.k]\]\s+(.*)", line)
        if not m:
            continue
        name = m.group(2)
        stage = next((s for s, pattern in STAGES if re.search(pattern, name)), "other")
        totals[stage] = totals.get(stage, 0) + float(m.group(1))
    for stage, share in sorted(totals.items(), key=lambda kv: -kv[1]):
        print(f"{share:6.1f} %  {stage}")


if __name__ == "__main__":
    main()
