(voice_kal_diphone)
(format t "kal: %l\n" (cdr (assoc (quote Text) UttTypes)))
(voice_pc_diphone)(voice_kal_diphone)
(format t "kal after pc: %l\n" (cdr (assoc (quote Text) UttTypes)))
