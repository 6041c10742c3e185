<?xml version="1.0" encoding="UTF-8"?>

<scenario:scenario xmlns:scenario="urn:roborescue:map:scenario">
  <scenario:refuge scenario:location="250" scenario:bedCapacity="1000" scenario:refillCapacity="1000" />
  <scenario:refuge scenario:location="86" scenario:bedCapacity="1000" scenario:refillCapacity="1000" />
  <scenario:refuge scenario:location="160" scenario:bedCapacity="1000" scenario:refillCapacity="1000" />
  <scenario:fire scenario:location="155" />
  <scenario:fire scenario:location="180" />
  <scenario:fire scenario:location="224" />
  <scenario:fire scenario:location="252" />
  <scenario:fire scenario:location="326" />
  <scenario:fire scenario:location="380" />
  <scenario:fire scenario:location="416" />
  <scenario:fire scenario:location="474" />
  <scenario:fire scenario:location="559" />
  <scenario:fire scenario:location="597" />
  <scenario:hydrant scenario:location="705" />
  <scenario:hydrant scenario:location="758" />
  <scenario:hydrant scenario:location="998" />
  <scenario:hydrant scenario:location="789" />
  <scenario:firestation scenario:location="209" />
  <scenario:civilian scenario:location="573" />
  <scenario:civilian scenario:location="146" />
  <scenario:civilian scenario:location="134" />
  <scenario:civilian scenario:location="317" />
  <scenario:civilian scenario:location="302" />
  <scenario:civilian scenario:location="305" />
  <scenario:civilian scenario:location="99" />
  <scenario:civilian scenario:location="555" />
  <scenario:civilian scenario:location="579" />
  <scenario:civilian scenario:location="551" />
  <scenario:civilian scenario:location="589" />
  <scenario:civilian scenario:location="251" />
  <scenario:civilian scenario:location="139" />
  <scenario:civilian scenario:location="265" />
  <scenario:civilian scenario:location="266" />
  <scenario:civilian scenario:location="526" />
  <scenario:civilian scenario:location="237" />
  <scenario:civilian scenario:location="403" />
  <scenario:civilian scenario:location="269" />
  <scenario:civilian scenario:location="94" />
  <scenario:firebrigade scenario:location="916" />
  <scenario:firebrigade scenario:location="882" />
  <scenario:firebrigade scenario:location="749" />
  <scenario:firebrigade scenario:location="901" />
  <scenario:firebrigade scenario:location="1072" />
  <scenario:firebrigade scenario:location="963" />
  <scenario:firebrigade scenario:location="904" />
  <scenario:firebrigade scenario:location="997" />
  <scenario:firebrigade scenario:location="634" />
  <scenario:firebrigade scenario:location="657" />
  <scenario:firebrigade scenario:location="1084" />
  <scenario:firebrigade scenario:location="978" />
  <scenario:firebrigade scenario:location="1046" />
  <scenario:firebrigade scenario:location="978" />
  <scenario:firebrigade scenario:location="1084" />
  <scenario:firebrigade scenario:location="901" />
</scenario:scenario>
