(voice_cmu_us_slt_arctic_hts)
(voice_lp_diphone)
(format t "lp after slt: %l\n" int_lr_params)
