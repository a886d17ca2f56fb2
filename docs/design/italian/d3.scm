(load "lib.scm")
(show "Ho un assegno in bianco")
(show "ho un assegno in bianco")
(show "Ho un")
