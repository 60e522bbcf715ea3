<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_1.dtd'>
<!--
  Clocks, bool, bounded int, const, invariants, controllable and nature's edges,
  control queries and plain ones.

  Robot must leave `idle` by x = 5 (its invariant) and may go to `goal` from x = 2,
  setting done and counting n. Nature may send Env to `fail` once x > 3, unless done.
  1. control: A<> Robot.goal: go at x = 2. satisfied.
  2. control: A[] !Env.fail: go at x in [2,3]; then done blocks nature. satisfied.
  3. control: A[] n == 0: the invariant forces Robot to move by x = 5, and moving counts. not satisfied.
  4. E<> Env.fail: wait past x = 3 and take nature's edge. satisfied.
  5. A[] Robot.idle imply x <= 5: the invariant. satisfied.
  expect: sat sat unsat sat sat
-->
<nta>
  <declaration>clock x;
bool done = false;
int[0,3] n = 0;
const int D = 2;</declaration>
  <template>
    <name x="5" y="5">Robot</name>
    <location id="id0" x="0" y="0"><name>idle</name><label kind="invariant">x &lt;= 5</label></location>
    <location id="id1" x="100" y="0"><name>goal</name></location>
    <init ref="id0"/>
    <transition>
      <source ref="id0"/><target ref="id1"/>
      <label kind="guard">x &gt;= D</label>
      <label kind="assignment">n := n + 1, done = true</label>
    </transition>
  </template>
  <template>
    <name>Env</name>
    <location id="e0"><name>ok</name></location>
    <location id="e1"><name>fail</name></location>
    <init ref="e0"/>
    <transition controllable="false">
      <source ref="e0"/><target ref="e1"/>
      <label kind="guard">x &gt; 3 &amp;&amp; !done</label>
    </transition>
  </template>
  <system>system Robot, Env;</system>
  <queries>
    <query><formula>control: A&lt;&gt; Robot.goal</formula><comment/></query>
    <query><formula>control: A[] !Env.fail</formula><comment/></query>
    <query><formula>control: A[] n == 0</formula><comment/></query>
    <query><formula>E&lt;&gt; Env.fail</formula><comment/></query>
    <query><formula>A[] Robot.idle imply x &lt;= 5</formula><comment/></query>
  </queries>
</nta>
