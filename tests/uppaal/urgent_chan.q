control: A<> S.a && x >= 1
control: A<> S.b && x == 0
E<> S.a && x > 0
control: A[] !(N.n1 && S.a)
