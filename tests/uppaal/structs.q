E<> done && cur == buf[1]
E<> done && cur == buf[0] && buf[0].prio < buf[1].prio
A[] done imply (cur == buf[0] || cur == buf[1])
A[] done imply cur.prio >= buf[0].prio && cur.prio >= buf[1].prio
E<> len == 2 && buf[0] == buf[1]
E<> done && cur != buf[1] && buf[0].prio == buf[1].prio
