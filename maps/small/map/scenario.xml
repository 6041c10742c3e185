<?xml version="1.0" encoding="UTF-8"?>

<scenario:scenario xmlns:scenario="urn:roborescue:map:scenario">
  <scenario:refuge scenario:location="4" scenario:bedCapacity="1000" scenario:refillCapacity="1000" />
  <scenario:fire scenario:location="21" />
  <scenario:fire scenario:location="26" />
  <scenario:fire scenario:location="38" />
  <scenario:firestation scenario:location="22" />
  <scenario:firebrigade scenario:location="56" />
  <scenario:firebrigade scenario:location="43" />
  <scenario:firebrigade scenario:location="67" />
  <scenario:firebrigade scenario:location="66" />
  <scenario:firebrigade scenario:location="66" />
  <scenario:firebrigade scenario:location="77" />
  <scenario:firebrigade scenario:location="44" />
  <scenario:firebrigade scenario:location="72" />
</scenario:scenario>
