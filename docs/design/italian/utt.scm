(voice_pc_diphone)
(format t "%l\n" (cdr (assoc (quote Text) UttTypes)))
