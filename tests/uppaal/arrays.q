control: A<> Ctl.s2 && a[2] == 1 && heard[2]
control: A<> heard[0] && heard[1]
control: A<> exists (i : id_t) Worker(i).w2
control: A<> (sum (i : id_t) a[i]) == 2
control: A<> (Ctl.s2 & Worker(2).w2)
