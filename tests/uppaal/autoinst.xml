<?xml version="1.0" encoding="utf-8"?>
<!--
  An auto-instantiated template: `system P;` with P(const id_t id) makes P(0), P(1), P(2).
  P(i) may finish only when count == i, and counts.
  1. control: A<> forall (i : id_t) P(i).done: finish in the order 0, 1, 2. satisfied.
  2. control: A<> P(2).done && count == 1: P(2) finishes only at count 2, making it 3. not satisfied.
  expect: sat unsat
-->
<nta>
  <declaration>typedef int[0,2] id_t;
int[0,3] count = 0;</declaration>
  <template>
    <name>P</name>
    <parameter>const id_t id</parameter>
    <location id="i"><name>idle</name></location>
    <location id="d"><name>done</name></location>
    <init ref="i"/>
    <transition><source ref="i"/><target ref="d"/>
      <label kind="guard">count == id</label>
      <label kind="assignment">count++</label></transition>
  </template>
  <system>system P;</system>
  <queries>
    <query><formula>control: A&lt;&gt; forall (i : id_t) P(i).done</formula></query>
    <query><formula>control: A&lt;&gt; P(2).done &amp;&amp; count == 1</formula></query>
  </queries>
</nta>
