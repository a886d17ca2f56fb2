(load "lib.scm")
(show "sì è perché più città")
