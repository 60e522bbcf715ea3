<?xml version="1.0" encoding="utf-8"?>
<!--
  Functions with locals, `for`, `while`, `if` (on constants and on the state), early
  `return`, reference and value parameters, `forall` in a function.

  v starts {1,2,3,4}: total() = 10, all_pos() holds.
  l0 -> l1: bump(c, total()) adds 10 to c = 0 unless that passes 10 (it does not): c = 10.
  l1 -> l2: shift() moves v left: {2,3,4,0}; total() = 9, all_pos() fails.
  l2 -> l3 needs total() == 9 && !all_pos(): enabled.
  l3 -> l4 needs sign(c - 11) == -1: c - 11 = -1, sign is -1: enabled.
  1. control: A<> P.l3 && c == 10 && v[0] == 2: satisfied.
  2. control: A<> P.l3 && v[3] == 4: v[3] is 0 after the shift. not satisfied.
  3. control: A<> P.l4: satisfied.
  expect: sat unsat sat
-->
<nta>
  <declaration>
int[0,10] c = 0;
int[0,10] v[4] = {1, 2, 3, 4};
const int N = 4;

int total() {
    int s = 0;
    int i;
    for (i = 0; i &lt; N; i++) {
        s += v[i];
    }
    return s;
}

void bump(int &amp;x, int by) {
    if (x + by &lt;= 10) {
        x = x + by;
    } else {
        x = 10;
    }
}

bool all_pos() {
    return forall (i : int[0,N-1]) v[i] &gt; 0;
}

void shift() {
    int i = 0;
    while (i &lt; N - 1) {
        v[i] = v[i + 1];
        i++;
    }
    v[N - 1] = 0;
}

int sign(int x) {
    if (x &lt; 0) return -1;
    if (x == 0) return 0;
    return 1;
}
</declaration>
  <template>
    <name>P</name>
    <location id="a"><name>l0</name></location>
    <location id="b"><name>l1</name></location>
    <location id="c"><name>l2</name></location>
    <location id="d"><name>l3</name></location>
    <location id="e"><name>l4</name></location>
    <init ref="a"/>
    <transition><source ref="a"/><target ref="b"/>
      <label kind="guard">all_pos()</label>
      <label kind="assignment">bump(c, total())</label></transition>
    <transition><source ref="b"/><target ref="c"/>
      <label kind="assignment">shift()</label></transition>
    <transition><source ref="c"/><target ref="d"/>
      <label kind="guard">total() == 9 &amp;&amp; !all_pos()</label></transition>
    <transition><source ref="d"/><target ref="e"/>
      <label kind="guard">sign(c - 11) == -1</label></transition>
  </template>
  <system>system P;</system>
  <queries>
    <query><formula>control: A&lt;&gt; P.l3 &amp;&amp; c == 10 &amp;&amp; v[0] == 2</formula></query>
    <query><formula>control: A&lt;&gt; P.l3 &amp;&amp; v[3] == 4</formula></query>
    <query><formula>control: A&lt;&gt; P.l4</formula></query>
  </queries>
</nta>
