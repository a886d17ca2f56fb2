;; The relations of three Italian phrases, dumped by lib.scm's `show`
;; (run from this folder: festival -b front.scm).
(load "lib.scm")
(show "Ha un assegno in bianco")
(show "cinquanta cinquecento 50 500")
(show "l'assegno dell'uomo")
