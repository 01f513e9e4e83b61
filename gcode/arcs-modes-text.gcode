; roadfuse sample: arcs both ways, relative XYZ, G92, inches, firmware retraction and
; text commands whose words look like axes. Two concentric half circles 0.4 mm apart.
; expect: layers=1 pairs=1 spacing_mm=0.4
M82
G90
G1 Z0.2 F600
G92 E0
M117 X999 Y999 E999 not a move
EXCLUDE_OBJECT_DEFINE NAME=ring CENTER=0,0 X=5
SET_PRESSURE_ADVANCE ADVANCE=0.04
M486 AE999
G1 X10 Y0 F3000
G3 X-10 Y0 I-10 J0 E1.0 F1200 ; upper half, counter-clockwise
G10
G91
G1 X-0.4 F3000
G90
G11
G92 E0
G2 X10.4 Y0 R10.4 E1.04 F1200 ; back over the top, clockwise, R form
G20
G1 X0 Y0 F100
G21
