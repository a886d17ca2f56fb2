(load "synth.scm")
(speak_with_contour "lp_diphone" "Ha un assegno in bianco" '((0 180) (1 180)) "lp-flat180.wav")
(speak_with_contour "pc_diphone" "Ha un assegno in bianco" '((0 110) (1 110)) "pc-flat110.wav")
