#!/usr/bin/env python3
"""Writes the sample G-code files in gcode/ (run from the repository root).

The samples are small programs a printer could run: the method paper's two-road cases D and E
(Onyx, 0.4 mm nozzle, 18 mm/s), and a 20 mm solid square at sound settings and the same
square under-extruded. Roads use PrusaSlicer's conventions (relative E, ;LAYER_CHANGE, ;Z:,
;HEIGHT:, ;TYPE:, ;WIDTH: tags) and its flow model: area = h (w - h (1 - pi/4)).
"""
import math
import pathlib

FILAMENT_MM = 1.75
FILAMENT_AREA = math.pi * FILAMENT_MM ** 2 / 4


def spacing(width, height):
    return width - height * (1 - math.pi / 4)


class Program:
    def __init__(self, title, nozzle_c, bed_c):
        self.lines = [
            f"; {title}",
            "; roadfuse sample G-code: PrusaSlicer-style tags, relative extrusion",
            "G21 ; mm",
            "G90 ; absolute positions",
            "M83 ; relative E",
            f"M104 S{nozzle_c}",
            f"M140 S{bed_c}",
            f"M190 S{bed_c}",
            f"M109 S{nozzle_c}",
            "G28",
            "G92 E0",
        ]
        self.x = self.y = 0.0

    def layer(self, z, height):
        self.lines += [";LAYER_CHANGE", f";Z:{z:.3f}", f";HEIGHT:{height:.3f}", "G92 E0",
                       f"G1 Z{z:.3f} F600"]

    def feature(self, name, width):
        self.lines += [f";TYPE:{name}", f";WIDTH:{width:.4f}"]

    def travel(self, x, y):
        self.lines.append(f"G1 X{x:.4f} Y{y:.4f} F9000")
        self.x, self.y = x, y

    def extrude(self, x, y, area_mm2, speed_mm_s):
        length = math.hypot(x - self.x, y - self.y)
        e = area_mm2 * length / FILAMENT_AREA
        self.lines.append(f"G1 X{x:.4f} Y{y:.4f} E{e:.5f} F{speed_mm_s * 60:.0f}")
        self.x, self.y = x, y

    def finish(self, settings):
        self.lines += ["M104 S0", "M140 S0", "G1 Z20 F600", "M84", ""]
        self.lines += [f"; {k} = {v}" for k, v in settings.items()]
        return "\n".join(self.lines) + "\n"


def two_roads(title, height, spacing_mm, area_both_mm2):
    """Two parallel 30 mm roads laid one after the other, centre lines spacing_mm apart."""
    p = Program(title, 270, 80)
    area = area_both_mm2 / 2
    width = area / height + height * (1 - math.pi / 4)
    p.layer(height, height)
    p.feature("Solid infill", width)
    x0, x1, y0 = 100.0, 130.0, 100.0
    p.travel(x0, y0)
    p.extrude(x1, y0, area, 18)
    p.travel(x1, y0 + spacing_mm)
    p.extrude(x0, y0 + spacing_mm, area, 18)
    return p.finish({"layer_height": height, "first_layer_height": height,
                     "nozzle_diameter": 0.4, "filament_diameter": FILAMENT_MM,
                     "extrusion_width": f"{width:.4f}", "solid_infill_extrusion_width": f"{width:.4f}",
                     "extrusion_multiplier": 1})


def square(title, flow, layers=4, height=0.2, width=0.45, size=20.0):
    """A solid square: one perimeter loop and rectilinear solid infill, alternating 0/90 deg."""
    p = Program(title, 260, 80)
    s = spacing(width, height)
    area = height * s * flow
    x0 = y0 = 100.0
    for n in range(layers):
        z = height * (n + 1)
        p.layer(z, height)
        p.feature("External perimeter", width)
        corners = [(x0, y0), (x0 + size, y0), (x0 + size, y0 + size), (x0, y0 + size), (x0, y0)]
        p.travel(*corners[0])
        for c in corners[1:]:
            p.extrude(*c, area, 40)
        p.feature("Solid infill", width)
        lines = int((size - 2 * s) / s)
        for i in range(lines):
            offset = s * (i + 1)
            a, b = (x0 + s, x0 + size - s) if i % 2 == 0 else (x0 + size - s, x0 + s)
            # Even layers run along X, odd layers along Y.
            start, end = ((a, y0 + offset), (b, y0 + offset)) if n % 2 == 0 else \
                ((y0 + offset, a), (y0 + offset, b))
            if i == 0:
                p.travel(*start)
            else:
                p.extrude(*start, area, 60)
            p.extrude(*end, area, 60)
    return p.finish({"layer_height": height, "first_layer_height": height,
                     "nozzle_diameter": 0.4, "filament_diameter": FILAMENT_MM,
                     "extrusion_width": width, "perimeter_extrusion_width": width,
                     "solid_infill_extrusion_width": width, "extrusion_multiplier": flow,
                     "infill_overlap": "0%"})


def main():
    out = pathlib.Path("gcode")
    out.mkdir(exist_ok=True)
    samples = {
        "paper-case-d-two-roads.gcode": two_roads(
            "Method paper case D: nozzle height 0.172 mm, spacing 0.64 mm, 0.259 mm^2 both roads",
            0.172, 0.64, 0.259),
        "paper-case-e-two-roads.gcode": two_roads(
            "Method paper case E: nozzle height 0.179 mm, spacing 0.70 mm, 0.237 mm^2 both roads",
            0.179, 0.70, 0.237),
        "square-sound.gcode": square("20 mm solid square, 0.45 mm roads at PrusaSlicer spacing", 1.0),
        "square-underextruded.gcode": square(
            "20 mm solid square, the same paths at 80 % flow (under-extruded)", 0.8),
    }
    for name, text in samples.items():
        (out / name).write_text(text)


if __name__ == "__main__":
    main()
