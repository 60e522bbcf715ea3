A[] forall (i : id_t) forall (j : id_t) P(i).cs && P(j).cs imply i == j
A[] forall (i : id_t) P(i).cs imply holder == i
E<> all_visited() && !taken
E<> exists (i : id_t) visits[i] > 1
control: A<> (sum (i : id_t) visits[i]) == 3
control: A<> exists (i : id_t) visits[i] == 2
