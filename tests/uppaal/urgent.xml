<?xml version="1.0" encoding="utf-8"?>
<!--
  Committed and urgent locations. A starts committed (only its move may come first,
  and no time passes), then is urgent in `mid`: it reaches `end` at x = 0 with v = 2.
  Nature may move B once x > 0, so never while A is in start or mid.
  1. control: A<> A.end && v == 2 && x == 0: satisfied.
  2. control: A[] !(B.b1 && (A.start || A.mid)): satisfied.
  3. control: A[] !(B.b1 && A.end): nature moves B after. not satisfied.
  expect: sat sat unsat
-->
<nta>
  <declaration>clock x;
int[0,5] v = 0;</declaration>
  <template>
    <name>A</name>
    <location id="s"><name>start</name><committed/></location>
    <location id="m"><name>mid</name><urgent/></location>
    <location id="e"><name>end</name></location>
    <init ref="s"/>
    <transition><source ref="s"/><target ref="m"/><label kind="assignment">v = 1</label></transition>
    <transition><source ref="m"/><target ref="e"/><label kind="assignment">v = v + 1</label></transition>
  </template>
  <template>
    <name>B</name>
    <location id="b0"><name>b0</name></location>
    <location id="b1"><name>b1</name></location>
    <init ref="b0"/>
    <transition controllable="false"><source ref="b0"/><target ref="b1"/><label kind="guard">x &gt; 0</label></transition>
  </template>
  <system>system A, B;</system>
  <queries>
    <query><formula>control: A&lt;&gt; A.end &amp;&amp; v == 2 &amp;&amp; x == 0</formula></query>
    <query><formula>control: A[] !(B.b1 &amp;&amp; (A.start || A.mid))</formula></query>
    <query><formula>control: A[] !(B.b1 &amp;&amp; A.end)</formula></query>
  </queries>
</nta>
