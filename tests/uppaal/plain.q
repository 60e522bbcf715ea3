// the queries of plain.xta
E<> P.c
A<> P.b
A[] !P.c
E[] !P.c
control: A<> P.b
strategy S = control: A[] !P.c
saveStrategy("plain.strategy", S)
