(load "lib.scm")
(show "si e perche piu citta")
(show "perche'")
