; Method paper case D: nozzle height 0.172 mm, spacing 0.64 mm, 0.259 mm^2 both roads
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
;Z:0.172
;HEIGHT:0.172
G92 E0
G1 Z0.172 F600
;TYPE:Solid infill
;WIDTH:0.7898
G1 X100.0000 Y100.0000 F9000
G1 X130.0000 Y100.0000 E1.61520 F1080
G1 X130.0000 Y100.6400 F9000
G1 X100.0000 Y100.6400 E1.61520 F1080
M104 S0
M140 S0
G1 Z20 F600
M84

; layer_height = 0.172
; first_layer_height = 0.172
; nozzle_diameter = 0.4
; filament_diameter = 1.75
; extrusion_width = 0.7898
; solid_infill_extrusion_width = 0.7898
; extrusion_multiplier = 1
