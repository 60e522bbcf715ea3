<?xml version="1.0" encoding="utf-8"?>
<!--
  Quirks of real files: no global declaration, `int [-1,1]` with a space, a
  `<system>` inside the `<template>`, extra attributes, empty labels, an unnamed
  location, `:=` and `=` mixed.
  1. control: A<> P.b && P.d == -1: the edge sets d to -1. satisfied.
  expect: sat
-->
<nta>
  <template>
    <name x="1" y="2">P</name>
    <declaration>int [-1,1] d = 0;
clock t;</declaration>
    <location id="x0" x="0" y="0" color="#ff0000"><name x="3" y="4">a</name><label kind="invariant" x="0" y="0"></label></location>
    <location id="x1"><name>b</name></location>
    <location id="x2"></location>
    <init ref="x0"/>
    <transition action="go" x="5" y="5">
      <source ref="x0"/><target ref="x1"/>
      <label kind="select"></label>
      <label kind="guard" x="1" y="1"> </label>
      <label kind="synchronisation"></label>
      <label kind="assignment">d := -1, t = 0</label>
      <nail x="2" y="2"/>
    </transition>
    <system>system P;</system>
  </template>
  <queries>
    <query><formula>control: A&lt;&gt; P.b &amp;&amp; P.d == -1</formula><comment>with a comment</comment></query>
  </queries>
</nta>
