E<> len == 3
A[] !(User(0).inside && User(1).inside)
control: A<> User(0).inside
control: A[] len <= 2
control: A<> User(0).inside && User(1).inside
E<> User(2).inside && q[0] == 1 && q[1] == 2 && len == 2
E<> len == 2 && q[0] == q[1]
E<> len == 1 && q[1] != 0
