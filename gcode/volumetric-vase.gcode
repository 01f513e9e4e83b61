; roadfuse sample: volumetric E (M200 D1.75: E in mm^3) and an untagged spiral of five turns
; rising 0.2 mm per turn (layer_height below gives the pitch)
; layer_height = 0.2
; expect: layers=5 pairs=0
M200 D1.75
M83
G1 Z0.2 F600
G1 X10 Y0 F3000
G3 X10 Y0 Z0.4 I-10 J0 E5.03 F1200
G3 X10 Y0 Z0.6 I-10 J0 E5.03
G3 X10 Y0 Z0.8 I-10 J0 E5.03
G3 X10 Y0 Z1.0 I-10 J0 E5.03
G3 X10 Y0 Z1.2 I-10 J0 E5.03
