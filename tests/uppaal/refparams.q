control: A<> P2.b && shared == 2
control: A<> shared == 4
