; Method paper case E: nozzle height 0.179 mm, spacing 0.70 mm, 0.237 mm^2 both roads
; roadfuse sample G-code: PrusaSlicer-style tags, relative extrusion
G21 ; mm
G90 ; absolute positions
M83 ; relative E
M104 S270
M140 S80
M190 S80
M109 S270
G28
G92 E0
;LAYER_CHANGE
;Z:0.179
;HEIGHT:0.179
G92 E0
G1 Z0.179 F600
;TYPE:Solid infill
;WIDTH:0.7004
G1 X100.0000 Y100.0000 F9000
G1 X130.0000 Y100.0000 E1.47800 F1080
G1 X130.0000 Y100.7000 F9000
G1 X100.0000 Y100.7000 E1.47800 F1080
M104 S0
M140 S0
G1 Z20 F600
M84

; layer_height = 0.179
; first_layer_height = 0.179
; nozzle_diameter = 0.4
; filament_diameter = 1.75
; extrusion_width = 0.7004
; solid_infill_extrusion_width = 0.7004
; extrusion_multiplier = 1
