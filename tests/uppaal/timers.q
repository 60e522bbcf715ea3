E<> l[0].on && l[1].on && l[0].x - l[1].x >= 2
A[] l[0].on imply l[0].x <= 3
E<> l[0].on && l[0].x > 3
control: A<> l[0].on && l[1].on
E<> P0.off && l[0].x > 5 && l[1].on
A[] (P0.on imply l[0].on) && (l[0].on imply P0.on)
