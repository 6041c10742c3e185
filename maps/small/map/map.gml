<?xml version="1.0" encoding="UTF-8"?>

<rcr:map xmlns:rcr="urn:roborescue:map:gml" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns:gml="http://www.opengis.net/gml">
  <rcr:nodelist>
    <gml:Node gml:id="86">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="87">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>17.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="88">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>17.500,17.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="89">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.500,17.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="90">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="91">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>27.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="92">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>27.500,21.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="93">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.500,21.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="94">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="95">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>37.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="96">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>37.500,17.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="97">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.500,17.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="98">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="99">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>47.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="100">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>47.500,18.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="101">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.500,18.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="102">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="103">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>57.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="104">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>57.500,19.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="105">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.500,19.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="106">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>17.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="107">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="108">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.500,31.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="109">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>17.500,31.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="110">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>27.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="111">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="112">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.500,27.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="113">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>27.500,27.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="114">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>37.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="115">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="116">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.500,32.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="117">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>37.500,32.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="118">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>47.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="119">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="120">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.500,31.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="121">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>47.500,31.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="122">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>57.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="123">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="124">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.500,27.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="125">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>57.500,27.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="126">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="127">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>75.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="128">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>75.500,18.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="129">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,18.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="130">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="131">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>85.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="132">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>85.500,21.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="133">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.500,21.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="134">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="135">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>95.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="136">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>95.500,20.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="137">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.500,20.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="138">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="139">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>105.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="140">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>105.500,16.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="141">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.500,16.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="142">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="143">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>115.500,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="144">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>115.500,17.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="145">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.500,17.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="146">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>75.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="147">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="148">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,31.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="149">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>75.500,31.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="150">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>85.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="151">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="152">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.500,27.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="153">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>85.500,27.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="154">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>95.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="155">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="156">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.500,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="157">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>95.500,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="158">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>105.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="159">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="160">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.500,27.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="161">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>105.500,27.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="162">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>115.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="163">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.500,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="164">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.500,29.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="165">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>115.500,29.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="166">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="167">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>17.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="168">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>17.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="169">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="170">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="171">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>27.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="172">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>27.500,59.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="173">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.500,59.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="174">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="175">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>37.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="176">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>37.500,60.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="177">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.500,60.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="178">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="179">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>47.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="180">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>47.500,59.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="181">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.500,59.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="182">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="183">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>57.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="184">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>57.500,59.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="185">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.500,59.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="186">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>17.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="187">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="188">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.500,70.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="189">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>17.500,70.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="190">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>27.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="191">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="192">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.500,71.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="193">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>27.500,71.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="194">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>37.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="195">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="196">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.500,69.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="197">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>37.500,69.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="198">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>47.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="199">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="200">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.500,72.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="201">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>47.500,72.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="202">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>57.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="203">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="204">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.500,69.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="205">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>57.500,69.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="206">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="207">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>75.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="208">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>75.500,60.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="209">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,60.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="210">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="211">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>85.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="212">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>85.500,58.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="213">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.500,58.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="214">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="215">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>95.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="216">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>95.500,58.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="217">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.500,58.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="218">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="219">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>105.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="220">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>105.500,61.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="221">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.500,61.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="222">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="223">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>115.500,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="224">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>115.500,60.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="225">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.500,60.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="226">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>75.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="227">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="228">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,69.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="229">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>75.500,69.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="230">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>85.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="231">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="232">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.500,68.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="233">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>85.500,68.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="234">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>95.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="235">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="236">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="237">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>95.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="238">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>105.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="239">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="240">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.500,69.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="241">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>105.500,69.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="242">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>115.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="243">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.500,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="244">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.500,69.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="245">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>115.500,69.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="246">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>0.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="247">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="248">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="249">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>0.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="250">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>58.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="251">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="252">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="253">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>58.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="254">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="255">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>124.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="256">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>124.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="257">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="258">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>0.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="259">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="260">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="261">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>0.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="262">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>58.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="263">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="264">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="265">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>58.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="266">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="267">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>124.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="268">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>124.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="269">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="270">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>0.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="271">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="272">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="273">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>0.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="274">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>58.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="275">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="276">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="277">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>58.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="278">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="279">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>124.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="280">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>124.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="281">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="282">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="283">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>17.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="284">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="285">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="286">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="287">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>27.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="288">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="289">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="290">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="291">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>37.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="292">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="293">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="294">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="295">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>47.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="296">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="297">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="298">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="299">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>57.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="300">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="301">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>75.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="302">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="303">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="304">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="305">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>85.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="306">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="307">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="308">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="309">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>95.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="310">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="311">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="312">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="313">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>105.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="314">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.000,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="315">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.000,8.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="316">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="317">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>115.500,0.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="318">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="319">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="320">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="321">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="322">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="323">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="324">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="325">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="326">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="327">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="328">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="329">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="330">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="331">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="332">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.000,40.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="333">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.000,48.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="334">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="335">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="336">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>17.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="337">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>8.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="338">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="339">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="340">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>27.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="341">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>18.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="342">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="343">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="344">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>37.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="345">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>28.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="346">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="347">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="348">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>47.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="349">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>38.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="350">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>57.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="351">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>48.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="352">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="353">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="354">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>75.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="355">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="356">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="357">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="358">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>85.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="359">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="360">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="361">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="362">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>95.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="363">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>86.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="364">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.000,80.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="365">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.000,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="366">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>105.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="367">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>96.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="368">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>115.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="369">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>106.500,88.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
  </rcr:nodelist>
  <rcr:edgelist>
    <gml:Edge gml:id="370">
      <gml:directedNode orientation="-" xlink:href="#86"/>
      <gml:directedNode orientation="+" xlink:href="#87"/>
    </gml:Edge>
    <gml:Edge gml:id="371">
      <gml:directedNode orientation="-" xlink:href="#87"/>
      <gml:directedNode orientation="+" xlink:href="#88"/>
    </gml:Edge>
    <gml:Edge gml:id="372">
      <gml:directedNode orientation="-" xlink:href="#88"/>
      <gml:directedNode orientation="+" xlink:href="#89"/>
    </gml:Edge>
    <gml:Edge gml:id="373">
      <gml:directedNode orientation="-" xlink:href="#89"/>
      <gml:directedNode orientation="+" xlink:href="#86"/>
    </gml:Edge>
    <gml:Edge gml:id="374">
      <gml:directedNode orientation="-" xlink:href="#90"/>
      <gml:directedNode orientation="+" xlink:href="#91"/>
    </gml:Edge>
    <gml:Edge gml:id="375">
      <gml:directedNode orientation="-" xlink:href="#91"/>
      <gml:directedNode orientation="+" xlink:href="#92"/>
    </gml:Edge>
    <gml:Edge gml:id="376">
      <gml:directedNode orientation="-" xlink:href="#92"/>
      <gml:directedNode orientation="+" xlink:href="#93"/>
    </gml:Edge>
    <gml:Edge gml:id="377">
      <gml:directedNode orientation="-" xlink:href="#93"/>
      <gml:directedNode orientation="+" xlink:href="#90"/>
    </gml:Edge>
    <gml:Edge gml:id="378">
      <gml:directedNode orientation="-" xlink:href="#94"/>
      <gml:directedNode orientation="+" xlink:href="#95"/>
    </gml:Edge>
    <gml:Edge gml:id="379">
      <gml:directedNode orientation="-" xlink:href="#95"/>
      <gml:directedNode orientation="+" xlink:href="#96"/>
    </gml:Edge>
    <gml:Edge gml:id="380">
      <gml:directedNode orientation="-" xlink:href="#96"/>
      <gml:directedNode orientation="+" xlink:href="#97"/>
    </gml:Edge>
    <gml:Edge gml:id="381">
      <gml:directedNode orientation="-" xlink:href="#97"/>
      <gml:directedNode orientation="+" xlink:href="#94"/>
    </gml:Edge>
    <gml:Edge gml:id="382">
      <gml:directedNode orientation="-" xlink:href="#98"/>
      <gml:directedNode orientation="+" xlink:href="#99"/>
    </gml:Edge>
    <gml:Edge gml:id="383">
      <gml:directedNode orientation="-" xlink:href="#99"/>
      <gml:directedNode orientation="+" xlink:href="#100"/>
    </gml:Edge>
    <gml:Edge gml:id="384">
      <gml:directedNode orientation="-" xlink:href="#100"/>
      <gml:directedNode orientation="+" xlink:href="#101"/>
    </gml:Edge>
    <gml:Edge gml:id="385">
      <gml:directedNode orientation="-" xlink:href="#101"/>
      <gml:directedNode orientation="+" xlink:href="#98"/>
    </gml:Edge>
    <gml:Edge gml:id="386">
      <gml:directedNode orientation="-" xlink:href="#102"/>
      <gml:directedNode orientation="+" xlink:href="#103"/>
    </gml:Edge>
    <gml:Edge gml:id="387">
      <gml:directedNode orientation="-" xlink:href="#103"/>
      <gml:directedNode orientation="+" xlink:href="#104"/>
    </gml:Edge>
    <gml:Edge gml:id="388">
      <gml:directedNode orientation="-" xlink:href="#104"/>
      <gml:directedNode orientation="+" xlink:href="#105"/>
    </gml:Edge>
    <gml:Edge gml:id="389">
      <gml:directedNode orientation="-" xlink:href="#105"/>
      <gml:directedNode orientation="+" xlink:href="#102"/>
    </gml:Edge>
    <gml:Edge gml:id="390">
      <gml:directedNode orientation="-" xlink:href="#106"/>
      <gml:directedNode orientation="+" xlink:href="#107"/>
    </gml:Edge>
    <gml:Edge gml:id="391">
      <gml:directedNode orientation="-" xlink:href="#107"/>
      <gml:directedNode orientation="+" xlink:href="#108"/>
    </gml:Edge>
    <gml:Edge gml:id="392">
      <gml:directedNode orientation="-" xlink:href="#108"/>
      <gml:directedNode orientation="+" xlink:href="#109"/>
    </gml:Edge>
    <gml:Edge gml:id="393">
      <gml:directedNode orientation="-" xlink:href="#109"/>
      <gml:directedNode orientation="+" xlink:href="#106"/>
    </gml:Edge>
    <gml:Edge gml:id="394">
      <gml:directedNode orientation="-" xlink:href="#110"/>
      <gml:directedNode orientation="+" xlink:href="#111"/>
    </gml:Edge>
    <gml:Edge gml:id="395">
      <gml:directedNode orientation="-" xlink:href="#111"/>
      <gml:directedNode orientation="+" xlink:href="#112"/>
    </gml:Edge>
    <gml:Edge gml:id="396">
      <gml:directedNode orientation="-" xlink:href="#112"/>
      <gml:directedNode orientation="+" xlink:href="#113"/>
    </gml:Edge>
    <gml:Edge gml:id="397">
      <gml:directedNode orientation="-" xlink:href="#113"/>
      <gml:directedNode orientation="+" xlink:href="#110"/>
    </gml:Edge>
    <gml:Edge gml:id="398">
      <gml:directedNode orientation="-" xlink:href="#114"/>
      <gml:directedNode orientation="+" xlink:href="#115"/>
    </gml:Edge>
    <gml:Edge gml:id="399">
      <gml:directedNode orientation="-" xlink:href="#115"/>
      <gml:directedNode orientation="+" xlink:href="#116"/>
    </gml:Edge>
    <gml:Edge gml:id="400">
      <gml:directedNode orientation="-" xlink:href="#116"/>
      <gml:directedNode orientation="+" xlink:href="#117"/>
    </gml:Edge>
    <gml:Edge gml:id="401">
      <gml:directedNode orientation="-" xlink:href="#117"/>
      <gml:directedNode orientation="+" xlink:href="#114"/>
    </gml:Edge>
    <gml:Edge gml:id="402">
      <gml:directedNode orientation="-" xlink:href="#118"/>
      <gml:directedNode orientation="+" xlink:href="#119"/>
    </gml:Edge>
    <gml:Edge gml:id="403">
      <gml:directedNode orientation="-" xlink:href="#119"/>
      <gml:directedNode orientation="+" xlink:href="#120"/>
    </gml:Edge>
    <gml:Edge gml:id="404">
      <gml:directedNode orientation="-" xlink:href="#120"/>
      <gml:directedNode orientation="+" xlink:href="#121"/>
    </gml:Edge>
    <gml:Edge gml:id="405">
      <gml:directedNode orientation="-" xlink:href="#121"/>
      <gml:directedNode orientation="+" xlink:href="#118"/>
    </gml:Edge>
    <gml:Edge gml:id="406">
      <gml:directedNode orientation="-" xlink:href="#122"/>
      <gml:directedNode orientation="+" xlink:href="#123"/>
    </gml:Edge>
    <gml:Edge gml:id="407">
      <gml:directedNode orientation="-" xlink:href="#123"/>
      <gml:directedNode orientation="+" xlink:href="#124"/>
    </gml:Edge>
    <gml:Edge gml:id="408">
      <gml:directedNode orientation="-" xlink:href="#124"/>
      <gml:directedNode orientation="+" xlink:href="#125"/>
    </gml:Edge>
    <gml:Edge gml:id="409">
      <gml:directedNode orientation="-" xlink:href="#125"/>
      <gml:directedNode orientation="+" xlink:href="#122"/>
    </gml:Edge>
    <gml:Edge gml:id="410">
      <gml:directedNode orientation="-" xlink:href="#126"/>
      <gml:directedNode orientation="+" xlink:href="#127"/>
    </gml:Edge>
    <gml:Edge gml:id="411">
      <gml:directedNode orientation="-" xlink:href="#127"/>
      <gml:directedNode orientation="+" xlink:href="#128"/>
    </gml:Edge>
    <gml:Edge gml:id="412">
      <gml:directedNode orientation="-" xlink:href="#128"/>
      <gml:directedNode orientation="+" xlink:href="#129"/>
    </gml:Edge>
    <gml:Edge gml:id="413">
      <gml:directedNode orientation="-" xlink:href="#129"/>
      <gml:directedNode orientation="+" xlink:href="#126"/>
    </gml:Edge>
    <gml:Edge gml:id="414">
      <gml:directedNode orientation="-" xlink:href="#130"/>
      <gml:directedNode orientation="+" xlink:href="#131"/>
    </gml:Edge>
    <gml:Edge gml:id="415">
      <gml:directedNode orientation="-" xlink:href="#131"/>
      <gml:directedNode orientation="+" xlink:href="#132"/>
    </gml:Edge>
    <gml:Edge gml:id="416">
      <gml:directedNode orientation="-" xlink:href="#132"/>
      <gml:directedNode orientation="+" xlink:href="#133"/>
    </gml:Edge>
    <gml:Edge gml:id="417">
      <gml:directedNode orientation="-" xlink:href="#133"/>
      <gml:directedNode orientation="+" xlink:href="#130"/>
    </gml:Edge>
    <gml:Edge gml:id="418">
      <gml:directedNode orientation="-" xlink:href="#134"/>
      <gml:directedNode orientation="+" xlink:href="#135"/>
    </gml:Edge>
    <gml:Edge gml:id="419">
      <gml:directedNode orientation="-" xlink:href="#135"/>
      <gml:directedNode orientation="+" xlink:href="#136"/>
    </gml:Edge>
    <gml:Edge gml:id="420">
      <gml:directedNode orientation="-" xlink:href="#136"/>
      <gml:directedNode orientation="+" xlink:href="#137"/>
    </gml:Edge>
    <gml:Edge gml:id="421">
      <gml:directedNode orientation="-" xlink:href="#137"/>
      <gml:directedNode orientation="+" xlink:href="#134"/>
    </gml:Edge>
    <gml:Edge gml:id="422">
      <gml:directedNode orientation="-" xlink:href="#138"/>
      <gml:directedNode orientation="+" xlink:href="#139"/>
    </gml:Edge>
    <gml:Edge gml:id="423">
      <gml:directedNode orientation="-" xlink:href="#139"/>
      <gml:directedNode orientation="+" xlink:href="#140"/>
    </gml:Edge>
    <gml:Edge gml:id="424">
      <gml:directedNode orientation="-" xlink:href="#140"/>
      <gml:directedNode orientation="+" xlink:href="#141"/>
    </gml:Edge>
    <gml:Edge gml:id="425">
      <gml:directedNode orientation="-" xlink:href="#141"/>
      <gml:directedNode orientation="+" xlink:href="#138"/>
    </gml:Edge>
    <gml:Edge gml:id="426">
      <gml:directedNode orientation="-" xlink:href="#142"/>
      <gml:directedNode orientation="+" xlink:href="#143"/>
    </gml:Edge>
    <gml:Edge gml:id="427">
      <gml:directedNode orientation="-" xlink:href="#143"/>
      <gml:directedNode orientation="+" xlink:href="#144"/>
    </gml:Edge>
    <gml:Edge gml:id="428">
      <gml:directedNode orientation="-" xlink:href="#144"/>
      <gml:directedNode orientation="+" xlink:href="#145"/>
    </gml:Edge>
    <gml:Edge gml:id="429">
      <gml:directedNode orientation="-" xlink:href="#145"/>
      <gml:directedNode orientation="+" xlink:href="#142"/>
    </gml:Edge>
    <gml:Edge gml:id="430">
      <gml:directedNode orientation="-" xlink:href="#146"/>
      <gml:directedNode orientation="+" xlink:href="#147"/>
    </gml:Edge>
    <gml:Edge gml:id="431">
      <gml:directedNode orientation="-" xlink:href="#147"/>
      <gml:directedNode orientation="+" xlink:href="#148"/>
    </gml:Edge>
    <gml:Edge gml:id="432">
      <gml:directedNode orientation="-" xlink:href="#148"/>
      <gml:directedNode orientation="+" xlink:href="#149"/>
    </gml:Edge>
    <gml:Edge gml:id="433">
      <gml:directedNode orientation="-" xlink:href="#149"/>
      <gml:directedNode orientation="+" xlink:href="#146"/>
    </gml:Edge>
    <gml:Edge gml:id="434">
      <gml:directedNode orientation="-" xlink:href="#150"/>
      <gml:directedNode orientation="+" xlink:href="#151"/>
    </gml:Edge>
    <gml:Edge gml:id="435">
      <gml:directedNode orientation="-" xlink:href="#151"/>
      <gml:directedNode orientation="+" xlink:href="#152"/>
    </gml:Edge>
    <gml:Edge gml:id="436">
      <gml:directedNode orientation="-" xlink:href="#152"/>
      <gml:directedNode orientation="+" xlink:href="#153"/>
    </gml:Edge>
    <gml:Edge gml:id="437">
      <gml:directedNode orientation="-" xlink:href="#153"/>
      <gml:directedNode orientation="+" xlink:href="#150"/>
    </gml:Edge>
    <gml:Edge gml:id="438">
      <gml:directedNode orientation="-" xlink:href="#154"/>
      <gml:directedNode orientation="+" xlink:href="#155"/>
    </gml:Edge>
    <gml:Edge gml:id="439">
      <gml:directedNode orientation="-" xlink:href="#155"/>
      <gml:directedNode orientation="+" xlink:href="#156"/>
    </gml:Edge>
    <gml:Edge gml:id="440">
      <gml:directedNode orientation="-" xlink:href="#156"/>
      <gml:directedNode orientation="+" xlink:href="#157"/>
    </gml:Edge>
    <gml:Edge gml:id="441">
      <gml:directedNode orientation="-" xlink:href="#157"/>
      <gml:directedNode orientation="+" xlink:href="#154"/>
    </gml:Edge>
    <gml:Edge gml:id="442">
      <gml:directedNode orientation="-" xlink:href="#158"/>
      <gml:directedNode orientation="+" xlink:href="#159"/>
    </gml:Edge>
    <gml:Edge gml:id="443">
      <gml:directedNode orientation="-" xlink:href="#159"/>
      <gml:directedNode orientation="+" xlink:href="#160"/>
    </gml:Edge>
    <gml:Edge gml:id="444">
      <gml:directedNode orientation="-" xlink:href="#160"/>
      <gml:directedNode orientation="+" xlink:href="#161"/>
    </gml:Edge>
    <gml:Edge gml:id="445">
      <gml:directedNode orientation="-" xlink:href="#161"/>
      <gml:directedNode orientation="+" xlink:href="#158"/>
    </gml:Edge>
    <gml:Edge gml:id="446">
      <gml:directedNode orientation="-" xlink:href="#162"/>
      <gml:directedNode orientation="+" xlink:href="#163"/>
    </gml:Edge>
    <gml:Edge gml:id="447">
      <gml:directedNode orientation="-" xlink:href="#163"/>
      <gml:directedNode orientation="+" xlink:href="#164"/>
    </gml:Edge>
    <gml:Edge gml:id="448">
      <gml:directedNode orientation="-" xlink:href="#164"/>
      <gml:directedNode orientation="+" xlink:href="#165"/>
    </gml:Edge>
    <gml:Edge gml:id="449">
      <gml:directedNode orientation="-" xlink:href="#165"/>
      <gml:directedNode orientation="+" xlink:href="#162"/>
    </gml:Edge>
    <gml:Edge gml:id="450">
      <gml:directedNode orientation="-" xlink:href="#166"/>
      <gml:directedNode orientation="+" xlink:href="#167"/>
    </gml:Edge>
    <gml:Edge gml:id="451">
      <gml:directedNode orientation="-" xlink:href="#167"/>
      <gml:directedNode orientation="+" xlink:href="#168"/>
    </gml:Edge>
    <gml:Edge gml:id="452">
      <gml:directedNode orientation="-" xlink:href="#168"/>
      <gml:directedNode orientation="+" xlink:href="#169"/>
    </gml:Edge>
    <gml:Edge gml:id="453">
      <gml:directedNode orientation="-" xlink:href="#169"/>
      <gml:directedNode orientation="+" xlink:href="#166"/>
    </gml:Edge>
    <gml:Edge gml:id="454">
      <gml:directedNode orientation="-" xlink:href="#170"/>
      <gml:directedNode orientation="+" xlink:href="#171"/>
    </gml:Edge>
    <gml:Edge gml:id="455">
      <gml:directedNode orientation="-" xlink:href="#171"/>
      <gml:directedNode orientation="+" xlink:href="#172"/>
    </gml:Edge>
    <gml:Edge gml:id="456">
      <gml:directedNode orientation="-" xlink:href="#172"/>
      <gml:directedNode orientation="+" xlink:href="#173"/>
    </gml:Edge>
    <gml:Edge gml:id="457">
      <gml:directedNode orientation="-" xlink:href="#173"/>
      <gml:directedNode orientation="+" xlink:href="#170"/>
    </gml:Edge>
    <gml:Edge gml:id="458">
      <gml:directedNode orientation="-" xlink:href="#174"/>
      <gml:directedNode orientation="+" xlink:href="#175"/>
    </gml:Edge>
    <gml:Edge gml:id="459">
      <gml:directedNode orientation="-" xlink:href="#175"/>
      <gml:directedNode orientation="+" xlink:href="#176"/>
    </gml:Edge>
    <gml:Edge gml:id="460">
      <gml:directedNode orientation="-" xlink:href="#176"/>
      <gml:directedNode orientation="+" xlink:href="#177"/>
    </gml:Edge>
    <gml:Edge gml:id="461">
      <gml:directedNode orientation="-" xlink:href="#177"/>
      <gml:directedNode orientation="+" xlink:href="#174"/>
    </gml:Edge>
    <gml:Edge gml:id="462">
      <gml:directedNode orientation="-" xlink:href="#178"/>
      <gml:directedNode orientation="+" xlink:href="#179"/>
    </gml:Edge>
    <gml:Edge gml:id="463">
      <gml:directedNode orientation="-" xlink:href="#179"/>
      <gml:directedNode orientation="+" xlink:href="#180"/>
    </gml:Edge>
    <gml:Edge gml:id="464">
      <gml:directedNode orientation="-" xlink:href="#180"/>
      <gml:directedNode orientation="+" xlink:href="#181"/>
    </gml:Edge>
    <gml:Edge gml:id="465">
      <gml:directedNode orientation="-" xlink:href="#181"/>
      <gml:directedNode orientation="+" xlink:href="#178"/>
    </gml:Edge>
    <gml:Edge gml:id="466">
      <gml:directedNode orientation="-" xlink:href="#182"/>
      <gml:directedNode orientation="+" xlink:href="#183"/>
    </gml:Edge>
    <gml:Edge gml:id="467">
      <gml:directedNode orientation="-" xlink:href="#183"/>
      <gml:directedNode orientation="+" xlink:href="#184"/>
    </gml:Edge>
    <gml:Edge gml:id="468">
      <gml:directedNode orientation="-" xlink:href="#184"/>
      <gml:directedNode orientation="+" xlink:href="#185"/>
    </gml:Edge>
    <gml:Edge gml:id="469">
      <gml:directedNode orientation="-" xlink:href="#185"/>
      <gml:directedNode orientation="+" xlink:href="#182"/>
    </gml:Edge>
    <gml:Edge gml:id="470">
      <gml:directedNode orientation="-" xlink:href="#186"/>
      <gml:directedNode orientation="+" xlink:href="#187"/>
    </gml:Edge>
    <gml:Edge gml:id="471">
      <gml:directedNode orientation="-" xlink:href="#187"/>
      <gml:directedNode orientation="+" xlink:href="#188"/>
    </gml:Edge>
    <gml:Edge gml:id="472">
      <gml:directedNode orientation="-" xlink:href="#188"/>
      <gml:directedNode orientation="+" xlink:href="#189"/>
    </gml:Edge>
    <gml:Edge gml:id="473">
      <gml:directedNode orientation="-" xlink:href="#189"/>
      <gml:directedNode orientation="+" xlink:href="#186"/>
    </gml:Edge>
    <gml:Edge gml:id="474">
      <gml:directedNode orientation="-" xlink:href="#190"/>
      <gml:directedNode orientation="+" xlink:href="#191"/>
    </gml:Edge>
    <gml:Edge gml:id="475">
      <gml:directedNode orientation="-" xlink:href="#191"/>
      <gml:directedNode orientation="+" xlink:href="#192"/>
    </gml:Edge>
    <gml:Edge gml:id="476">
      <gml:directedNode orientation="-" xlink:href="#192"/>
      <gml:directedNode orientation="+" xlink:href="#193"/>
    </gml:Edge>
    <gml:Edge gml:id="477">
      <gml:directedNode orientation="-" xlink:href="#193"/>
      <gml:directedNode orientation="+" xlink:href="#190"/>
    </gml:Edge>
    <gml:Edge gml:id="478">
      <gml:directedNode orientation="-" xlink:href="#194"/>
      <gml:directedNode orientation="+" xlink:href="#195"/>
    </gml:Edge>
    <gml:Edge gml:id="479">
      <gml:directedNode orientation="-" xlink:href="#195"/>
      <gml:directedNode orientation="+" xlink:href="#196"/>
    </gml:Edge>
    <gml:Edge gml:id="480">
      <gml:directedNode orientation="-" xlink:href="#196"/>
      <gml:directedNode orientation="+" xlink:href="#197"/>
    </gml:Edge>
    <gml:Edge gml:id="481">
      <gml:directedNode orientation="-" xlink:href="#197"/>
      <gml:directedNode orientation="+" xlink:href="#194"/>
    </gml:Edge>
    <gml:Edge gml:id="482">
      <gml:directedNode orientation="-" xlink:href="#198"/>
      <gml:directedNode orientation="+" xlink:href="#199"/>
    </gml:Edge>
    <gml:Edge gml:id="483">
      <gml:directedNode orientation="-" xlink:href="#199"/>
      <gml:directedNode orientation="+" xlink:href="#200"/>
    </gml:Edge>
    <gml:Edge gml:id="484">
      <gml:directedNode orientation="-" xlink:href="#200"/>
      <gml:directedNode orientation="+" xlink:href="#201"/>
    </gml:Edge>
    <gml:Edge gml:id="485">
      <gml:directedNode orientation="-" xlink:href="#201"/>
      <gml:directedNode orientation="+" xlink:href="#198"/>
    </gml:Edge>
    <gml:Edge gml:id="486">
      <gml:directedNode orientation="-" xlink:href="#202"/>
      <gml:directedNode orientation="+" xlink:href="#203"/>
    </gml:Edge>
    <gml:Edge gml:id="487">
      <gml:directedNode orientation="-" xlink:href="#203"/>
      <gml:directedNode orientation="+" xlink:href="#204"/>
    </gml:Edge>
    <gml:Edge gml:id="488">
      <gml:directedNode orientation="-" xlink:href="#204"/>
      <gml:directedNode orientation="+" xlink:href="#205"/>
    </gml:Edge>
    <gml:Edge gml:id="489">
      <gml:directedNode orientation="-" xlink:href="#205"/>
      <gml:directedNode orientation="+" xlink:href="#202"/>
    </gml:Edge>
    <gml:Edge gml:id="490">
      <gml:directedNode orientation="-" xlink:href="#206"/>
      <gml:directedNode orientation="+" xlink:href="#207"/>
    </gml:Edge>
    <gml:Edge gml:id="491">
      <gml:directedNode orientation="-" xlink:href="#207"/>
      <gml:directedNode orientation="+" xlink:href="#208"/>
    </gml:Edge>
    <gml:Edge gml:id="492">
      <gml:directedNode orientation="-" xlink:href="#208"/>
      <gml:directedNode orientation="+" xlink:href="#209"/>
    </gml:Edge>
    <gml:Edge gml:id="493">
      <gml:directedNode orientation="-" xlink:href="#209"/>
      <gml:directedNode orientation="+" xlink:href="#206"/>
    </gml:Edge>
    <gml:Edge gml:id="494">
      <gml:directedNode orientation="-" xlink:href="#210"/>
      <gml:directedNode orientation="+" xlink:href="#211"/>
    </gml:Edge>
    <gml:Edge gml:id="495">
      <gml:directedNode orientation="-" xlink:href="#211"/>
      <gml:directedNode orientation="+" xlink:href="#212"/>
    </gml:Edge>
    <gml:Edge gml:id="496">
      <gml:directedNode orientation="-" xlink:href="#212"/>
      <gml:directedNode orientation="+" xlink:href="#213"/>
    </gml:Edge>
    <gml:Edge gml:id="497">
      <gml:directedNode orientation="-" xlink:href="#213"/>
      <gml:directedNode orientation="+" xlink:href="#210"/>
    </gml:Edge>
    <gml:Edge gml:id="498">
      <gml:directedNode orientation="-" xlink:href="#214"/>
      <gml:directedNode orientation="+" xlink:href="#215"/>
    </gml:Edge>
    <gml:Edge gml:id="499">
      <gml:directedNode orientation="-" xlink:href="#215"/>
      <gml:directedNode orientation="+" xlink:href="#216"/>
    </gml:Edge>
    <gml:Edge gml:id="500">
      <gml:directedNode orientation="-" xlink:href="#216"/>
      <gml:directedNode orientation="+" xlink:href="#217"/>
    </gml:Edge>
    <gml:Edge gml:id="501">
      <gml:directedNode orientation="-" xlink:href="#217"/>
      <gml:directedNode orientation="+" xlink:href="#214"/>
    </gml:Edge>
    <gml:Edge gml:id="502">
      <gml:directedNode orientation="-" xlink:href="#218"/>
      <gml:directedNode orientation="+" xlink:href="#219"/>
    </gml:Edge>
    <gml:Edge gml:id="503">
      <gml:directedNode orientation="-" xlink:href="#219"/>
      <gml:directedNode orientation="+" xlink:href="#220"/>
    </gml:Edge>
    <gml:Edge gml:id="504">
      <gml:directedNode orientation="-" xlink:href="#220"/>
      <gml:directedNode orientation="+" xlink:href="#221"/>
    </gml:Edge>
    <gml:Edge gml:id="505">
      <gml:directedNode orientation="-" xlink:href="#221"/>
      <gml:directedNode orientation="+" xlink:href="#218"/>
    </gml:Edge>
    <gml:Edge gml:id="506">
      <gml:directedNode orientation="-" xlink:href="#222"/>
      <gml:directedNode orientation="+" xlink:href="#223"/>
    </gml:Edge>
    <gml:Edge gml:id="507">
      <gml:directedNode orientation="-" xlink:href="#223"/>
      <gml:directedNode orientation="+" xlink:href="#224"/>
    </gml:Edge>
    <gml:Edge gml:id="508">
      <gml:directedNode orientation="-" xlink:href="#224"/>
      <gml:directedNode orientation="+" xlink:href="#225"/>
    </gml:Edge>
    <gml:Edge gml:id="509">
      <gml:directedNode orientation="-" xlink:href="#225"/>
      <gml:directedNode orientation="+" xlink:href="#222"/>
    </gml:Edge>
    <gml:Edge gml:id="510">
      <gml:directedNode orientation="-" xlink:href="#226"/>
      <gml:directedNode orientation="+" xlink:href="#227"/>
    </gml:Edge>
    <gml:Edge gml:id="511">
      <gml:directedNode orientation="-" xlink:href="#227"/>
      <gml:directedNode orientation="+" xlink:href="#228"/>
    </gml:Edge>
    <gml:Edge gml:id="512">
      <gml:directedNode orientation="-" xlink:href="#228"/>
      <gml:directedNode orientation="+" xlink:href="#229"/>
    </gml:Edge>
    <gml:Edge gml:id="513">
      <gml:directedNode orientation="-" xlink:href="#229"/>
      <gml:directedNode orientation="+" xlink:href="#226"/>
    </gml:Edge>
    <gml:Edge gml:id="514">
      <gml:directedNode orientation="-" xlink:href="#230"/>
      <gml:directedNode orientation="+" xlink:href="#231"/>
    </gml:Edge>
    <gml:Edge gml:id="515">
      <gml:directedNode orientation="-" xlink:href="#231"/>
      <gml:directedNode orientation="+" xlink:href="#232"/>
    </gml:Edge>
    <gml:Edge gml:id="516">
      <gml:directedNode orientation="-" xlink:href="#232"/>
      <gml:directedNode orientation="+" xlink:href="#233"/>
    </gml:Edge>
    <gml:Edge gml:id="517">
      <gml:directedNode orientation="-" xlink:href="#233"/>
      <gml:directedNode orientation="+" xlink:href="#230"/>
    </gml:Edge>
    <gml:Edge gml:id="518">
      <gml:directedNode orientation="-" xlink:href="#234"/>
      <gml:directedNode orientation="+" xlink:href="#235"/>
    </gml:Edge>
    <gml:Edge gml:id="519">
      <gml:directedNode orientation="-" xlink:href="#235"/>
      <gml:directedNode orientation="+" xlink:href="#236"/>
    </gml:Edge>
    <gml:Edge gml:id="520">
      <gml:directedNode orientation="-" xlink:href="#236"/>
      <gml:directedNode orientation="+" xlink:href="#237"/>
    </gml:Edge>
    <gml:Edge gml:id="521">
      <gml:directedNode orientation="-" xlink:href="#237"/>
      <gml:directedNode orientation="+" xlink:href="#234"/>
    </gml:Edge>
    <gml:Edge gml:id="522">
      <gml:directedNode orientation="-" xlink:href="#238"/>
      <gml:directedNode orientation="+" xlink:href="#239"/>
    </gml:Edge>
    <gml:Edge gml:id="523">
      <gml:directedNode orientation="-" xlink:href="#239"/>
      <gml:directedNode orientation="+" xlink:href="#240"/>
    </gml:Edge>
    <gml:Edge gml:id="524">
      <gml:directedNode orientation="-" xlink:href="#240"/>
      <gml:directedNode orientation="+" xlink:href="#241"/>
    </gml:Edge>
    <gml:Edge gml:id="525">
      <gml:directedNode orientation="-" xlink:href="#241"/>
      <gml:directedNode orientation="+" xlink:href="#238"/>
    </gml:Edge>
    <gml:Edge gml:id="526">
      <gml:directedNode orientation="-" xlink:href="#242"/>
      <gml:directedNode orientation="+" xlink:href="#243"/>
    </gml:Edge>
    <gml:Edge gml:id="527">
      <gml:directedNode orientation="-" xlink:href="#243"/>
      <gml:directedNode orientation="+" xlink:href="#244"/>
    </gml:Edge>
    <gml:Edge gml:id="528">
      <gml:directedNode orientation="-" xlink:href="#244"/>
      <gml:directedNode orientation="+" xlink:href="#245"/>
    </gml:Edge>
    <gml:Edge gml:id="529">
      <gml:directedNode orientation="-" xlink:href="#245"/>
      <gml:directedNode orientation="+" xlink:href="#242"/>
    </gml:Edge>
    <gml:Edge gml:id="530">
      <gml:directedNode orientation="-" xlink:href="#246"/>
      <gml:directedNode orientation="+" xlink:href="#247"/>
    </gml:Edge>
    <gml:Edge gml:id="531">
      <gml:directedNode orientation="-" xlink:href="#247"/>
      <gml:directedNode orientation="+" xlink:href="#248"/>
    </gml:Edge>
    <gml:Edge gml:id="532">
      <gml:directedNode orientation="-" xlink:href="#248"/>
      <gml:directedNode orientation="+" xlink:href="#249"/>
    </gml:Edge>
    <gml:Edge gml:id="533">
      <gml:directedNode orientation="-" xlink:href="#249"/>
      <gml:directedNode orientation="+" xlink:href="#246"/>
    </gml:Edge>
    <gml:Edge gml:id="534">
      <gml:directedNode orientation="-" xlink:href="#250"/>
      <gml:directedNode orientation="+" xlink:href="#251"/>
    </gml:Edge>
    <gml:Edge gml:id="535">
      <gml:directedNode orientation="-" xlink:href="#251"/>
      <gml:directedNode orientation="+" xlink:href="#252"/>
    </gml:Edge>
    <gml:Edge gml:id="536">
      <gml:directedNode orientation="-" xlink:href="#252"/>
      <gml:directedNode orientation="+" xlink:href="#253"/>
    </gml:Edge>
    <gml:Edge gml:id="537">
      <gml:directedNode orientation="-" xlink:href="#253"/>
      <gml:directedNode orientation="+" xlink:href="#250"/>
    </gml:Edge>
    <gml:Edge gml:id="538">
      <gml:directedNode orientation="-" xlink:href="#254"/>
      <gml:directedNode orientation="+" xlink:href="#255"/>
    </gml:Edge>
    <gml:Edge gml:id="539">
      <gml:directedNode orientation="-" xlink:href="#255"/>
      <gml:directedNode orientation="+" xlink:href="#256"/>
    </gml:Edge>
    <gml:Edge gml:id="540">
      <gml:directedNode orientation="-" xlink:href="#256"/>
      <gml:directedNode orientation="+" xlink:href="#257"/>
    </gml:Edge>
    <gml:Edge gml:id="541">
      <gml:directedNode orientation="-" xlink:href="#257"/>
      <gml:directedNode orientation="+" xlink:href="#254"/>
    </gml:Edge>
    <gml:Edge gml:id="542">
      <gml:directedNode orientation="-" xlink:href="#258"/>
      <gml:directedNode orientation="+" xlink:href="#259"/>
    </gml:Edge>
    <gml:Edge gml:id="543">
      <gml:directedNode orientation="-" xlink:href="#259"/>
      <gml:directedNode orientation="+" xlink:href="#260"/>
    </gml:Edge>
    <gml:Edge gml:id="544">
      <gml:directedNode orientation="-" xlink:href="#260"/>
      <gml:directedNode orientation="+" xlink:href="#261"/>
    </gml:Edge>
    <gml:Edge gml:id="545">
      <gml:directedNode orientation="-" xlink:href="#261"/>
      <gml:directedNode orientation="+" xlink:href="#258"/>
    </gml:Edge>
    <gml:Edge gml:id="546">
      <gml:directedNode orientation="-" xlink:href="#262"/>
      <gml:directedNode orientation="+" xlink:href="#263"/>
    </gml:Edge>
    <gml:Edge gml:id="547">
      <gml:directedNode orientation="-" xlink:href="#263"/>
      <gml:directedNode orientation="+" xlink:href="#264"/>
    </gml:Edge>
    <gml:Edge gml:id="548">
      <gml:directedNode orientation="-" xlink:href="#264"/>
      <gml:directedNode orientation="+" xlink:href="#265"/>
    </gml:Edge>
    <gml:Edge gml:id="549">
      <gml:directedNode orientation="-" xlink:href="#265"/>
      <gml:directedNode orientation="+" xlink:href="#262"/>
    </gml:Edge>
    <gml:Edge gml:id="550">
      <gml:directedNode orientation="-" xlink:href="#266"/>
      <gml:directedNode orientation="+" xlink:href="#267"/>
    </gml:Edge>
    <gml:Edge gml:id="551">
      <gml:directedNode orientation="-" xlink:href="#267"/>
      <gml:directedNode orientation="+" xlink:href="#268"/>
    </gml:Edge>
    <gml:Edge gml:id="552">
      <gml:directedNode orientation="-" xlink:href="#268"/>
      <gml:directedNode orientation="+" xlink:href="#269"/>
    </gml:Edge>
    <gml:Edge gml:id="553">
      <gml:directedNode orientation="-" xlink:href="#269"/>
      <gml:directedNode orientation="+" xlink:href="#266"/>
    </gml:Edge>
    <gml:Edge gml:id="554">
      <gml:directedNode orientation="-" xlink:href="#270"/>
      <gml:directedNode orientation="+" xlink:href="#271"/>
    </gml:Edge>
    <gml:Edge gml:id="555">
      <gml:directedNode orientation="-" xlink:href="#271"/>
      <gml:directedNode orientation="+" xlink:href="#272"/>
    </gml:Edge>
    <gml:Edge gml:id="556">
      <gml:directedNode orientation="-" xlink:href="#272"/>
      <gml:directedNode orientation="+" xlink:href="#273"/>
    </gml:Edge>
    <gml:Edge gml:id="557">
      <gml:directedNode orientation="-" xlink:href="#273"/>
      <gml:directedNode orientation="+" xlink:href="#270"/>
    </gml:Edge>
    <gml:Edge gml:id="558">
      <gml:directedNode orientation="-" xlink:href="#274"/>
      <gml:directedNode orientation="+" xlink:href="#275"/>
    </gml:Edge>
    <gml:Edge gml:id="559">
      <gml:directedNode orientation="-" xlink:href="#275"/>
      <gml:directedNode orientation="+" xlink:href="#276"/>
    </gml:Edge>
    <gml:Edge gml:id="560">
      <gml:directedNode orientation="-" xlink:href="#276"/>
      <gml:directedNode orientation="+" xlink:href="#277"/>
    </gml:Edge>
    <gml:Edge gml:id="561">
      <gml:directedNode orientation="-" xlink:href="#277"/>
      <gml:directedNode orientation="+" xlink:href="#274"/>
    </gml:Edge>
    <gml:Edge gml:id="562">
      <gml:directedNode orientation="-" xlink:href="#278"/>
      <gml:directedNode orientation="+" xlink:href="#279"/>
    </gml:Edge>
    <gml:Edge gml:id="563">
      <gml:directedNode orientation="-" xlink:href="#279"/>
      <gml:directedNode orientation="+" xlink:href="#280"/>
    </gml:Edge>
    <gml:Edge gml:id="564">
      <gml:directedNode orientation="-" xlink:href="#280"/>
      <gml:directedNode orientation="+" xlink:href="#281"/>
    </gml:Edge>
    <gml:Edge gml:id="565">
      <gml:directedNode orientation="-" xlink:href="#281"/>
      <gml:directedNode orientation="+" xlink:href="#278"/>
    </gml:Edge>
    <gml:Edge gml:id="566">
      <gml:directedNode orientation="-" xlink:href="#247"/>
      <gml:directedNode orientation="+" xlink:href="#282"/>
    </gml:Edge>
    <gml:Edge gml:id="567">
      <gml:directedNode orientation="-" xlink:href="#282"/>
      <gml:directedNode orientation="+" xlink:href="#283"/>
    </gml:Edge>
    <gml:Edge gml:id="568">
      <gml:directedNode orientation="-" xlink:href="#283"/>
      <gml:directedNode orientation="+" xlink:href="#284"/>
    </gml:Edge>
    <gml:Edge gml:id="569">
      <gml:directedNode orientation="-" xlink:href="#284"/>
      <gml:directedNode orientation="+" xlink:href="#285"/>
    </gml:Edge>
    <gml:Edge gml:id="570">
      <gml:directedNode orientation="-" xlink:href="#285"/>
      <gml:directedNode orientation="+" xlink:href="#87"/>
    </gml:Edge>
    <gml:Edge gml:id="571">
      <gml:directedNode orientation="-" xlink:href="#86"/>
      <gml:directedNode orientation="+" xlink:href="#248"/>
    </gml:Edge>
    <gml:Edge gml:id="572">
      <gml:directedNode orientation="-" xlink:href="#284"/>
      <gml:directedNode orientation="+" xlink:href="#286"/>
    </gml:Edge>
    <gml:Edge gml:id="573">
      <gml:directedNode orientation="-" xlink:href="#286"/>
      <gml:directedNode orientation="+" xlink:href="#287"/>
    </gml:Edge>
    <gml:Edge gml:id="574">
      <gml:directedNode orientation="-" xlink:href="#287"/>
      <gml:directedNode orientation="+" xlink:href="#288"/>
    </gml:Edge>
    <gml:Edge gml:id="575">
      <gml:directedNode orientation="-" xlink:href="#288"/>
      <gml:directedNode orientation="+" xlink:href="#289"/>
    </gml:Edge>
    <gml:Edge gml:id="576">
      <gml:directedNode orientation="-" xlink:href="#289"/>
      <gml:directedNode orientation="+" xlink:href="#91"/>
    </gml:Edge>
    <gml:Edge gml:id="577">
      <gml:directedNode orientation="-" xlink:href="#90"/>
      <gml:directedNode orientation="+" xlink:href="#285"/>
    </gml:Edge>
    <gml:Edge gml:id="578">
      <gml:directedNode orientation="-" xlink:href="#288"/>
      <gml:directedNode orientation="+" xlink:href="#290"/>
    </gml:Edge>
    <gml:Edge gml:id="579">
      <gml:directedNode orientation="-" xlink:href="#290"/>
      <gml:directedNode orientation="+" xlink:href="#291"/>
    </gml:Edge>
    <gml:Edge gml:id="580">
      <gml:directedNode orientation="-" xlink:href="#291"/>
      <gml:directedNode orientation="+" xlink:href="#292"/>
    </gml:Edge>
    <gml:Edge gml:id="581">
      <gml:directedNode orientation="-" xlink:href="#292"/>
      <gml:directedNode orientation="+" xlink:href="#293"/>
    </gml:Edge>
    <gml:Edge gml:id="582">
      <gml:directedNode orientation="-" xlink:href="#293"/>
      <gml:directedNode orientation="+" xlink:href="#95"/>
    </gml:Edge>
    <gml:Edge gml:id="583">
      <gml:directedNode orientation="-" xlink:href="#94"/>
      <gml:directedNode orientation="+" xlink:href="#289"/>
    </gml:Edge>
    <gml:Edge gml:id="584">
      <gml:directedNode orientation="-" xlink:href="#292"/>
      <gml:directedNode orientation="+" xlink:href="#294"/>
    </gml:Edge>
    <gml:Edge gml:id="585">
      <gml:directedNode orientation="-" xlink:href="#294"/>
      <gml:directedNode orientation="+" xlink:href="#295"/>
    </gml:Edge>
    <gml:Edge gml:id="586">
      <gml:directedNode orientation="-" xlink:href="#295"/>
      <gml:directedNode orientation="+" xlink:href="#296"/>
    </gml:Edge>
    <gml:Edge gml:id="587">
      <gml:directedNode orientation="-" xlink:href="#296"/>
      <gml:directedNode orientation="+" xlink:href="#297"/>
    </gml:Edge>
    <gml:Edge gml:id="588">
      <gml:directedNode orientation="-" xlink:href="#297"/>
      <gml:directedNode orientation="+" xlink:href="#99"/>
    </gml:Edge>
    <gml:Edge gml:id="589">
      <gml:directedNode orientation="-" xlink:href="#98"/>
      <gml:directedNode orientation="+" xlink:href="#293"/>
    </gml:Edge>
    <gml:Edge gml:id="590">
      <gml:directedNode orientation="-" xlink:href="#296"/>
      <gml:directedNode orientation="+" xlink:href="#298"/>
    </gml:Edge>
    <gml:Edge gml:id="591">
      <gml:directedNode orientation="-" xlink:href="#298"/>
      <gml:directedNode orientation="+" xlink:href="#299"/>
    </gml:Edge>
    <gml:Edge gml:id="592">
      <gml:directedNode orientation="-" xlink:href="#299"/>
      <gml:directedNode orientation="+" xlink:href="#250"/>
    </gml:Edge>
    <gml:Edge gml:id="593">
      <gml:directedNode orientation="-" xlink:href="#253"/>
      <gml:directedNode orientation="+" xlink:href="#103"/>
    </gml:Edge>
    <gml:Edge gml:id="594">
      <gml:directedNode orientation="-" xlink:href="#102"/>
      <gml:directedNode orientation="+" xlink:href="#297"/>
    </gml:Edge>
    <gml:Edge gml:id="595">
      <gml:directedNode orientation="-" xlink:href="#251"/>
      <gml:directedNode orientation="+" xlink:href="#300"/>
    </gml:Edge>
    <gml:Edge gml:id="596">
      <gml:directedNode orientation="-" xlink:href="#300"/>
      <gml:directedNode orientation="+" xlink:href="#301"/>
    </gml:Edge>
    <gml:Edge gml:id="597">
      <gml:directedNode orientation="-" xlink:href="#301"/>
      <gml:directedNode orientation="+" xlink:href="#302"/>
    </gml:Edge>
    <gml:Edge gml:id="598">
      <gml:directedNode orientation="-" xlink:href="#302"/>
      <gml:directedNode orientation="+" xlink:href="#303"/>
    </gml:Edge>
    <gml:Edge gml:id="599">
      <gml:directedNode orientation="-" xlink:href="#303"/>
      <gml:directedNode orientation="+" xlink:href="#127"/>
    </gml:Edge>
    <gml:Edge gml:id="600">
      <gml:directedNode orientation="-" xlink:href="#126"/>
      <gml:directedNode orientation="+" xlink:href="#252"/>
    </gml:Edge>
    <gml:Edge gml:id="601">
      <gml:directedNode orientation="-" xlink:href="#302"/>
      <gml:directedNode orientation="+" xlink:href="#304"/>
    </gml:Edge>
    <gml:Edge gml:id="602">
      <gml:directedNode orientation="-" xlink:href="#304"/>
      <gml:directedNode orientation="+" xlink:href="#305"/>
    </gml:Edge>
    <gml:Edge gml:id="603">
      <gml:directedNode orientation="-" xlink:href="#305"/>
      <gml:directedNode orientation="+" xlink:href="#306"/>
    </gml:Edge>
    <gml:Edge gml:id="604">
      <gml:directedNode orientation="-" xlink:href="#306"/>
      <gml:directedNode orientation="+" xlink:href="#307"/>
    </gml:Edge>
    <gml:Edge gml:id="605">
      <gml:directedNode orientation="-" xlink:href="#307"/>
      <gml:directedNode orientation="+" xlink:href="#131"/>
    </gml:Edge>
    <gml:Edge gml:id="606">
      <gml:directedNode orientation="-" xlink:href="#130"/>
      <gml:directedNode orientation="+" xlink:href="#303"/>
    </gml:Edge>
    <gml:Edge gml:id="607">
      <gml:directedNode orientation="-" xlink:href="#306"/>
      <gml:directedNode orientation="+" xlink:href="#308"/>
    </gml:Edge>
    <gml:Edge gml:id="608">
      <gml:directedNode orientation="-" xlink:href="#308"/>
      <gml:directedNode orientation="+" xlink:href="#309"/>
    </gml:Edge>
    <gml:Edge gml:id="609">
      <gml:directedNode orientation="-" xlink:href="#309"/>
      <gml:directedNode orientation="+" xlink:href="#310"/>
    </gml:Edge>
    <gml:Edge gml:id="610">
      <gml:directedNode orientation="-" xlink:href="#310"/>
      <gml:directedNode orientation="+" xlink:href="#311"/>
    </gml:Edge>
    <gml:Edge gml:id="611">
      <gml:directedNode orientation="-" xlink:href="#311"/>
      <gml:directedNode orientation="+" xlink:href="#135"/>
    </gml:Edge>
    <gml:Edge gml:id="612">
      <gml:directedNode orientation="-" xlink:href="#134"/>
      <gml:directedNode orientation="+" xlink:href="#307"/>
    </gml:Edge>
    <gml:Edge gml:id="613">
      <gml:directedNode orientation="-" xlink:href="#310"/>
      <gml:directedNode orientation="+" xlink:href="#312"/>
    </gml:Edge>
    <gml:Edge gml:id="614">
      <gml:directedNode orientation="-" xlink:href="#312"/>
      <gml:directedNode orientation="+" xlink:href="#313"/>
    </gml:Edge>
    <gml:Edge gml:id="615">
      <gml:directedNode orientation="-" xlink:href="#313"/>
      <gml:directedNode orientation="+" xlink:href="#314"/>
    </gml:Edge>
    <gml:Edge gml:id="616">
      <gml:directedNode orientation="-" xlink:href="#314"/>
      <gml:directedNode orientation="+" xlink:href="#315"/>
    </gml:Edge>
    <gml:Edge gml:id="617">
      <gml:directedNode orientation="-" xlink:href="#315"/>
      <gml:directedNode orientation="+" xlink:href="#139"/>
    </gml:Edge>
    <gml:Edge gml:id="618">
      <gml:directedNode orientation="-" xlink:href="#138"/>
      <gml:directedNode orientation="+" xlink:href="#311"/>
    </gml:Edge>
    <gml:Edge gml:id="619">
      <gml:directedNode orientation="-" xlink:href="#314"/>
      <gml:directedNode orientation="+" xlink:href="#316"/>
    </gml:Edge>
    <gml:Edge gml:id="620">
      <gml:directedNode orientation="-" xlink:href="#316"/>
      <gml:directedNode orientation="+" xlink:href="#317"/>
    </gml:Edge>
    <gml:Edge gml:id="621">
      <gml:directedNode orientation="-" xlink:href="#317"/>
      <gml:directedNode orientation="+" xlink:href="#254"/>
    </gml:Edge>
    <gml:Edge gml:id="622">
      <gml:directedNode orientation="-" xlink:href="#257"/>
      <gml:directedNode orientation="+" xlink:href="#143"/>
    </gml:Edge>
    <gml:Edge gml:id="623">
      <gml:directedNode orientation="-" xlink:href="#142"/>
      <gml:directedNode orientation="+" xlink:href="#315"/>
    </gml:Edge>
    <gml:Edge gml:id="624">
      <gml:directedNode orientation="-" xlink:href="#259"/>
      <gml:directedNode orientation="+" xlink:href="#107"/>
    </gml:Edge>
    <gml:Edge gml:id="625">
      <gml:directedNode orientation="-" xlink:href="#106"/>
      <gml:directedNode orientation="+" xlink:href="#318"/>
    </gml:Edge>
    <gml:Edge gml:id="626">
      <gml:directedNode orientation="-" xlink:href="#318"/>
      <gml:directedNode orientation="+" xlink:href="#319"/>
    </gml:Edge>
    <gml:Edge gml:id="627">
      <gml:directedNode orientation="-" xlink:href="#319"/>
      <gml:directedNode orientation="+" xlink:href="#167"/>
    </gml:Edge>
    <gml:Edge gml:id="628">
      <gml:directedNode orientation="-" xlink:href="#166"/>
      <gml:directedNode orientation="+" xlink:href="#260"/>
    </gml:Edge>
    <gml:Edge gml:id="629">
      <gml:directedNode orientation="-" xlink:href="#318"/>
      <gml:directedNode orientation="+" xlink:href="#111"/>
    </gml:Edge>
    <gml:Edge gml:id="630">
      <gml:directedNode orientation="-" xlink:href="#110"/>
      <gml:directedNode orientation="+" xlink:href="#320"/>
    </gml:Edge>
    <gml:Edge gml:id="631">
      <gml:directedNode orientation="-" xlink:href="#320"/>
      <gml:directedNode orientation="+" xlink:href="#321"/>
    </gml:Edge>
    <gml:Edge gml:id="632">
      <gml:directedNode orientation="-" xlink:href="#321"/>
      <gml:directedNode orientation="+" xlink:href="#171"/>
    </gml:Edge>
    <gml:Edge gml:id="633">
      <gml:directedNode orientation="-" xlink:href="#170"/>
      <gml:directedNode orientation="+" xlink:href="#319"/>
    </gml:Edge>
    <gml:Edge gml:id="634">
      <gml:directedNode orientation="-" xlink:href="#320"/>
      <gml:directedNode orientation="+" xlink:href="#115"/>
    </gml:Edge>
    <gml:Edge gml:id="635">
      <gml:directedNode orientation="-" xlink:href="#114"/>
      <gml:directedNode orientation="+" xlink:href="#322"/>
    </gml:Edge>
    <gml:Edge gml:id="636">
      <gml:directedNode orientation="-" xlink:href="#322"/>
      <gml:directedNode orientation="+" xlink:href="#323"/>
    </gml:Edge>
    <gml:Edge gml:id="637">
      <gml:directedNode orientation="-" xlink:href="#323"/>
      <gml:directedNode orientation="+" xlink:href="#175"/>
    </gml:Edge>
    <gml:Edge gml:id="638">
      <gml:directedNode orientation="-" xlink:href="#174"/>
      <gml:directedNode orientation="+" xlink:href="#321"/>
    </gml:Edge>
    <gml:Edge gml:id="639">
      <gml:directedNode orientation="-" xlink:href="#322"/>
      <gml:directedNode orientation="+" xlink:href="#119"/>
    </gml:Edge>
    <gml:Edge gml:id="640">
      <gml:directedNode orientation="-" xlink:href="#118"/>
      <gml:directedNode orientation="+" xlink:href="#324"/>
    </gml:Edge>
    <gml:Edge gml:id="641">
      <gml:directedNode orientation="-" xlink:href="#324"/>
      <gml:directedNode orientation="+" xlink:href="#325"/>
    </gml:Edge>
    <gml:Edge gml:id="642">
      <gml:directedNode orientation="-" xlink:href="#325"/>
      <gml:directedNode orientation="+" xlink:href="#179"/>
    </gml:Edge>
    <gml:Edge gml:id="643">
      <gml:directedNode orientation="-" xlink:href="#178"/>
      <gml:directedNode orientation="+" xlink:href="#323"/>
    </gml:Edge>
    <gml:Edge gml:id="644">
      <gml:directedNode orientation="-" xlink:href="#324"/>
      <gml:directedNode orientation="+" xlink:href="#123"/>
    </gml:Edge>
    <gml:Edge gml:id="645">
      <gml:directedNode orientation="-" xlink:href="#122"/>
      <gml:directedNode orientation="+" xlink:href="#262"/>
    </gml:Edge>
    <gml:Edge gml:id="646">
      <gml:directedNode orientation="-" xlink:href="#265"/>
      <gml:directedNode orientation="+" xlink:href="#183"/>
    </gml:Edge>
    <gml:Edge gml:id="647">
      <gml:directedNode orientation="-" xlink:href="#182"/>
      <gml:directedNode orientation="+" xlink:href="#325"/>
    </gml:Edge>
    <gml:Edge gml:id="648">
      <gml:directedNode orientation="-" xlink:href="#263"/>
      <gml:directedNode orientation="+" xlink:href="#147"/>
    </gml:Edge>
    <gml:Edge gml:id="649">
      <gml:directedNode orientation="-" xlink:href="#146"/>
      <gml:directedNode orientation="+" xlink:href="#326"/>
    </gml:Edge>
    <gml:Edge gml:id="650">
      <gml:directedNode orientation="-" xlink:href="#326"/>
      <gml:directedNode orientation="+" xlink:href="#327"/>
    </gml:Edge>
    <gml:Edge gml:id="651">
      <gml:directedNode orientation="-" xlink:href="#327"/>
      <gml:directedNode orientation="+" xlink:href="#207"/>
    </gml:Edge>
    <gml:Edge gml:id="652">
      <gml:directedNode orientation="-" xlink:href="#206"/>
      <gml:directedNode orientation="+" xlink:href="#264"/>
    </gml:Edge>
    <gml:Edge gml:id="653">
      <gml:directedNode orientation="-" xlink:href="#326"/>
      <gml:directedNode orientation="+" xlink:href="#151"/>
    </gml:Edge>
    <gml:Edge gml:id="654">
      <gml:directedNode orientation="-" xlink:href="#150"/>
      <gml:directedNode orientation="+" xlink:href="#328"/>
    </gml:Edge>
    <gml:Edge gml:id="655">
      <gml:directedNode orientation="-" xlink:href="#328"/>
      <gml:directedNode orientation="+" xlink:href="#329"/>
    </gml:Edge>
    <gml:Edge gml:id="656">
      <gml:directedNode orientation="-" xlink:href="#329"/>
      <gml:directedNode orientation="+" xlink:href="#211"/>
    </gml:Edge>
    <gml:Edge gml:id="657">
      <gml:directedNode orientation="-" xlink:href="#210"/>
      <gml:directedNode orientation="+" xlink:href="#327"/>
    </gml:Edge>
    <gml:Edge gml:id="658">
      <gml:directedNode orientation="-" xlink:href="#328"/>
      <gml:directedNode orientation="+" xlink:href="#155"/>
    </gml:Edge>
    <gml:Edge gml:id="659">
      <gml:directedNode orientation="-" xlink:href="#154"/>
      <gml:directedNode orientation="+" xlink:href="#330"/>
    </gml:Edge>
    <gml:Edge gml:id="660">
      <gml:directedNode orientation="-" xlink:href="#330"/>
      <gml:directedNode orientation="+" xlink:href="#331"/>
    </gml:Edge>
    <gml:Edge gml:id="661">
      <gml:directedNode orientation="-" xlink:href="#331"/>
      <gml:directedNode orientation="+" xlink:href="#215"/>
    </gml:Edge>
    <gml:Edge gml:id="662">
      <gml:directedNode orientation="-" xlink:href="#214"/>
      <gml:directedNode orientation="+" xlink:href="#329"/>
    </gml:Edge>
    <gml:Edge gml:id="663">
      <gml:directedNode orientation="-" xlink:href="#330"/>
      <gml:directedNode orientation="+" xlink:href="#159"/>
    </gml:Edge>
    <gml:Edge gml:id="664">
      <gml:directedNode orientation="-" xlink:href="#158"/>
      <gml:directedNode orientation="+" xlink:href="#332"/>
    </gml:Edge>
    <gml:Edge gml:id="665">
      <gml:directedNode orientation="-" xlink:href="#332"/>
      <gml:directedNode orientation="+" xlink:href="#333"/>
    </gml:Edge>
    <gml:Edge gml:id="666">
      <gml:directedNode orientation="-" xlink:href="#333"/>
      <gml:directedNode orientation="+" xlink:href="#219"/>
    </gml:Edge>
    <gml:Edge gml:id="667">
      <gml:directedNode orientation="-" xlink:href="#218"/>
      <gml:directedNode orientation="+" xlink:href="#331"/>
    </gml:Edge>
    <gml:Edge gml:id="668">
      <gml:directedNode orientation="-" xlink:href="#332"/>
      <gml:directedNode orientation="+" xlink:href="#163"/>
    </gml:Edge>
    <gml:Edge gml:id="669">
      <gml:directedNode orientation="-" xlink:href="#162"/>
      <gml:directedNode orientation="+" xlink:href="#266"/>
    </gml:Edge>
    <gml:Edge gml:id="670">
      <gml:directedNode orientation="-" xlink:href="#269"/>
      <gml:directedNode orientation="+" xlink:href="#223"/>
    </gml:Edge>
    <gml:Edge gml:id="671">
      <gml:directedNode orientation="-" xlink:href="#222"/>
      <gml:directedNode orientation="+" xlink:href="#333"/>
    </gml:Edge>
    <gml:Edge gml:id="672">
      <gml:directedNode orientation="-" xlink:href="#271"/>
      <gml:directedNode orientation="+" xlink:href="#187"/>
    </gml:Edge>
    <gml:Edge gml:id="673">
      <gml:directedNode orientation="-" xlink:href="#186"/>
      <gml:directedNode orientation="+" xlink:href="#334"/>
    </gml:Edge>
    <gml:Edge gml:id="674">
      <gml:directedNode orientation="-" xlink:href="#334"/>
      <gml:directedNode orientation="+" xlink:href="#335"/>
    </gml:Edge>
    <gml:Edge gml:id="675">
      <gml:directedNode orientation="-" xlink:href="#335"/>
      <gml:directedNode orientation="+" xlink:href="#336"/>
    </gml:Edge>
    <gml:Edge gml:id="676">
      <gml:directedNode orientation="-" xlink:href="#336"/>
      <gml:directedNode orientation="+" xlink:href="#337"/>
    </gml:Edge>
    <gml:Edge gml:id="677">
      <gml:directedNode orientation="-" xlink:href="#337"/>
      <gml:directedNode orientation="+" xlink:href="#272"/>
    </gml:Edge>
    <gml:Edge gml:id="678">
      <gml:directedNode orientation="-" xlink:href="#334"/>
      <gml:directedNode orientation="+" xlink:href="#191"/>
    </gml:Edge>
    <gml:Edge gml:id="679">
      <gml:directedNode orientation="-" xlink:href="#190"/>
      <gml:directedNode orientation="+" xlink:href="#338"/>
    </gml:Edge>
    <gml:Edge gml:id="680">
      <gml:directedNode orientation="-" xlink:href="#338"/>
      <gml:directedNode orientation="+" xlink:href="#339"/>
    </gml:Edge>
    <gml:Edge gml:id="681">
      <gml:directedNode orientation="-" xlink:href="#339"/>
      <gml:directedNode orientation="+" xlink:href="#340"/>
    </gml:Edge>
    <gml:Edge gml:id="682">
      <gml:directedNode orientation="-" xlink:href="#340"/>
      <gml:directedNode orientation="+" xlink:href="#341"/>
    </gml:Edge>
    <gml:Edge gml:id="683">
      <gml:directedNode orientation="-" xlink:href="#341"/>
      <gml:directedNode orientation="+" xlink:href="#335"/>
    </gml:Edge>
    <gml:Edge gml:id="684">
      <gml:directedNode orientation="-" xlink:href="#338"/>
      <gml:directedNode orientation="+" xlink:href="#195"/>
    </gml:Edge>
    <gml:Edge gml:id="685">
      <gml:directedNode orientation="-" xlink:href="#194"/>
      <gml:directedNode orientation="+" xlink:href="#342"/>
    </gml:Edge>
    <gml:Edge gml:id="686">
      <gml:directedNode orientation="-" xlink:href="#342"/>
      <gml:directedNode orientation="+" xlink:href="#343"/>
    </gml:Edge>
    <gml:Edge gml:id="687">
      <gml:directedNode orientation="-" xlink:href="#343"/>
      <gml:directedNode orientation="+" xlink:href="#344"/>
    </gml:Edge>
    <gml:Edge gml:id="688">
      <gml:directedNode orientation="-" xlink:href="#344"/>
      <gml:directedNode orientation="+" xlink:href="#345"/>
    </gml:Edge>
    <gml:Edge gml:id="689">
      <gml:directedNode orientation="-" xlink:href="#345"/>
      <gml:directedNode orientation="+" xlink:href="#339"/>
    </gml:Edge>
    <gml:Edge gml:id="690">
      <gml:directedNode orientation="-" xlink:href="#342"/>
      <gml:directedNode orientation="+" xlink:href="#199"/>
    </gml:Edge>
    <gml:Edge gml:id="691">
      <gml:directedNode orientation="-" xlink:href="#198"/>
      <gml:directedNode orientation="+" xlink:href="#346"/>
    </gml:Edge>
    <gml:Edge gml:id="692">
      <gml:directedNode orientation="-" xlink:href="#346"/>
      <gml:directedNode orientation="+" xlink:href="#347"/>
    </gml:Edge>
    <gml:Edge gml:id="693">
      <gml:directedNode orientation="-" xlink:href="#347"/>
      <gml:directedNode orientation="+" xlink:href="#348"/>
    </gml:Edge>
    <gml:Edge gml:id="694">
      <gml:directedNode orientation="-" xlink:href="#348"/>
      <gml:directedNode orientation="+" xlink:href="#349"/>
    </gml:Edge>
    <gml:Edge gml:id="695">
      <gml:directedNode orientation="-" xlink:href="#349"/>
      <gml:directedNode orientation="+" xlink:href="#343"/>
    </gml:Edge>
    <gml:Edge gml:id="696">
      <gml:directedNode orientation="-" xlink:href="#346"/>
      <gml:directedNode orientation="+" xlink:href="#203"/>
    </gml:Edge>
    <gml:Edge gml:id="697">
      <gml:directedNode orientation="-" xlink:href="#202"/>
      <gml:directedNode orientation="+" xlink:href="#274"/>
    </gml:Edge>
    <gml:Edge gml:id="698">
      <gml:directedNode orientation="-" xlink:href="#277"/>
      <gml:directedNode orientation="+" xlink:href="#350"/>
    </gml:Edge>
    <gml:Edge gml:id="699">
      <gml:directedNode orientation="-" xlink:href="#350"/>
      <gml:directedNode orientation="+" xlink:href="#351"/>
    </gml:Edge>
    <gml:Edge gml:id="700">
      <gml:directedNode orientation="-" xlink:href="#351"/>
      <gml:directedNode orientation="+" xlink:href="#347"/>
    </gml:Edge>
    <gml:Edge gml:id="701">
      <gml:directedNode orientation="-" xlink:href="#275"/>
      <gml:directedNode orientation="+" xlink:href="#227"/>
    </gml:Edge>
    <gml:Edge gml:id="702">
      <gml:directedNode orientation="-" xlink:href="#226"/>
      <gml:directedNode orientation="+" xlink:href="#352"/>
    </gml:Edge>
    <gml:Edge gml:id="703">
      <gml:directedNode orientation="-" xlink:href="#352"/>
      <gml:directedNode orientation="+" xlink:href="#353"/>
    </gml:Edge>
    <gml:Edge gml:id="704">
      <gml:directedNode orientation="-" xlink:href="#353"/>
      <gml:directedNode orientation="+" xlink:href="#354"/>
    </gml:Edge>
    <gml:Edge gml:id="705">
      <gml:directedNode orientation="-" xlink:href="#354"/>
      <gml:directedNode orientation="+" xlink:href="#355"/>
    </gml:Edge>
    <gml:Edge gml:id="706">
      <gml:directedNode orientation="-" xlink:href="#355"/>
      <gml:directedNode orientation="+" xlink:href="#276"/>
    </gml:Edge>
    <gml:Edge gml:id="707">
      <gml:directedNode orientation="-" xlink:href="#352"/>
      <gml:directedNode orientation="+" xlink:href="#231"/>
    </gml:Edge>
    <gml:Edge gml:id="708">
      <gml:directedNode orientation="-" xlink:href="#230"/>
      <gml:directedNode orientation="+" xlink:href="#356"/>
    </gml:Edge>
    <gml:Edge gml:id="709">
      <gml:directedNode orientation="-" xlink:href="#356"/>
      <gml:directedNode orientation="+" xlink:href="#357"/>
    </gml:Edge>
    <gml:Edge gml:id="710">
      <gml:directedNode orientation="-" xlink:href="#357"/>
      <gml:directedNode orientation="+" xlink:href="#358"/>
    </gml:Edge>
    <gml:Edge gml:id="711">
      <gml:directedNode orientation="-" xlink:href="#358"/>
      <gml:directedNode orientation="+" xlink:href="#359"/>
    </gml:Edge>
    <gml:Edge gml:id="712">
      <gml:directedNode orientation="-" xlink:href="#359"/>
      <gml:directedNode orientation="+" xlink:href="#353"/>
    </gml:Edge>
    <gml:Edge gml:id="713">
      <gml:directedNode orientation="-" xlink:href="#356"/>
      <gml:directedNode orientation="+" xlink:href="#235"/>
    </gml:Edge>
    <gml:Edge gml:id="714">
      <gml:directedNode orientation="-" xlink:href="#234"/>
      <gml:directedNode orientation="+" xlink:href="#360"/>
    </gml:Edge>
    <gml:Edge gml:id="715">
      <gml:directedNode orientation="-" xlink:href="#360"/>
      <gml:directedNode orientation="+" xlink:href="#361"/>
    </gml:Edge>
    <gml:Edge gml:id="716">
      <gml:directedNode orientation="-" xlink:href="#361"/>
      <gml:directedNode orientation="+" xlink:href="#362"/>
    </gml:Edge>
    <gml:Edge gml:id="717">
      <gml:directedNode orientation="-" xlink:href="#362"/>
      <gml:directedNode orientation="+" xlink:href="#363"/>
    </gml:Edge>
    <gml:Edge gml:id="718">
      <gml:directedNode orientation="-" xlink:href="#363"/>
      <gml:directedNode orientation="+" xlink:href="#357"/>
    </gml:Edge>
    <gml:Edge gml:id="719">
      <gml:directedNode orientation="-" xlink:href="#360"/>
      <gml:directedNode orientation="+" xlink:href="#239"/>
    </gml:Edge>
    <gml:Edge gml:id="720">
      <gml:directedNode orientation="-" xlink:href="#238"/>
      <gml:directedNode orientation="+" xlink:href="#364"/>
    </gml:Edge>
    <gml:Edge gml:id="721">
      <gml:directedNode orientation="-" xlink:href="#364"/>
      <gml:directedNode orientation="+" xlink:href="#365"/>
    </gml:Edge>
    <gml:Edge gml:id="722">
      <gml:directedNode orientation="-" xlink:href="#365"/>
      <gml:directedNode orientation="+" xlink:href="#366"/>
    </gml:Edge>
    <gml:Edge gml:id="723">
      <gml:directedNode orientation="-" xlink:href="#366"/>
      <gml:directedNode orientation="+" xlink:href="#367"/>
    </gml:Edge>
    <gml:Edge gml:id="724">
      <gml:directedNode orientation="-" xlink:href="#367"/>
      <gml:directedNode orientation="+" xlink:href="#361"/>
    </gml:Edge>
    <gml:Edge gml:id="725">
      <gml:directedNode orientation="-" xlink:href="#364"/>
      <gml:directedNode orientation="+" xlink:href="#243"/>
    </gml:Edge>
    <gml:Edge gml:id="726">
      <gml:directedNode orientation="-" xlink:href="#242"/>
      <gml:directedNode orientation="+" xlink:href="#278"/>
    </gml:Edge>
    <gml:Edge gml:id="727">
      <gml:directedNode orientation="-" xlink:href="#281"/>
      <gml:directedNode orientation="+" xlink:href="#368"/>
    </gml:Edge>
    <gml:Edge gml:id="728">
      <gml:directedNode orientation="-" xlink:href="#368"/>
      <gml:directedNode orientation="+" xlink:href="#369"/>
    </gml:Edge>
    <gml:Edge gml:id="729">
      <gml:directedNode orientation="-" xlink:href="#369"/>
      <gml:directedNode orientation="+" xlink:href="#365"/>
    </gml:Edge>
    <gml:Edge gml:id="730">
      <gml:directedNode orientation="-" xlink:href="#248"/>
      <gml:directedNode orientation="+" xlink:href="#259"/>
    </gml:Edge>
    <gml:Edge gml:id="731">
      <gml:directedNode orientation="-" xlink:href="#258"/>
      <gml:directedNode orientation="+" xlink:href="#249"/>
    </gml:Edge>
    <gml:Edge gml:id="732">
      <gml:directedNode orientation="-" xlink:href="#252"/>
      <gml:directedNode orientation="+" xlink:href="#263"/>
    </gml:Edge>
    <gml:Edge gml:id="733">
      <gml:directedNode orientation="-" xlink:href="#262"/>
      <gml:directedNode orientation="+" xlink:href="#253"/>
    </gml:Edge>
    <gml:Edge gml:id="734">
      <gml:directedNode orientation="-" xlink:href="#256"/>
      <gml:directedNode orientation="+" xlink:href="#267"/>
    </gml:Edge>
    <gml:Edge gml:id="735">
      <gml:directedNode orientation="-" xlink:href="#266"/>
      <gml:directedNode orientation="+" xlink:href="#257"/>
    </gml:Edge>
    <gml:Edge gml:id="736">
      <gml:directedNode orientation="-" xlink:href="#260"/>
      <gml:directedNode orientation="+" xlink:href="#271"/>
    </gml:Edge>
    <gml:Edge gml:id="737">
      <gml:directedNode orientation="-" xlink:href="#270"/>
      <gml:directedNode orientation="+" xlink:href="#261"/>
    </gml:Edge>
    <gml:Edge gml:id="738">
      <gml:directedNode orientation="-" xlink:href="#264"/>
      <gml:directedNode orientation="+" xlink:href="#275"/>
    </gml:Edge>
    <gml:Edge gml:id="739">
      <gml:directedNode orientation="-" xlink:href="#274"/>
      <gml:directedNode orientation="+" xlink:href="#265"/>
    </gml:Edge>
    <gml:Edge gml:id="740">
      <gml:directedNode orientation="-" xlink:href="#268"/>
      <gml:directedNode orientation="+" xlink:href="#279"/>
    </gml:Edge>
    <gml:Edge gml:id="741">
      <gml:directedNode orientation="-" xlink:href="#278"/>
      <gml:directedNode orientation="+" xlink:href="#269"/>
    </gml:Edge>
  </rcr:edgelist>
  <rcr:buildinglist>
    <rcr:building gml:id="1">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#370" rcr:neighbour="50"/>
        <gml:directedEdge orientation="+" xlink:href="#371"/>
        <gml:directedEdge orientation="+" xlink:href="#372"/>
        <gml:directedEdge orientation="+" xlink:href="#373"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2">
      <gml:Face rcr:floors="1" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#374" rcr:neighbour="51"/>
        <gml:directedEdge orientation="+" xlink:href="#375"/>
        <gml:directedEdge orientation="+" xlink:href="#376"/>
        <gml:directedEdge orientation="+" xlink:href="#377"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="3">
      <gml:Face rcr:floors="3" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#378" rcr:neighbour="52"/>
        <gml:directedEdge orientation="+" xlink:href="#379"/>
        <gml:directedEdge orientation="+" xlink:href="#380"/>
        <gml:directedEdge orientation="+" xlink:href="#381"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="4">
      <gml:Face rcr:floors="2" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#382" rcr:neighbour="53"/>
        <gml:directedEdge orientation="+" xlink:href="#383"/>
        <gml:directedEdge orientation="+" xlink:href="#384"/>
        <gml:directedEdge orientation="+" xlink:href="#385"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="5">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#386" rcr:neighbour="54"/>
        <gml:directedEdge orientation="+" xlink:href="#387"/>
        <gml:directedEdge orientation="+" xlink:href="#388"/>
        <gml:directedEdge orientation="+" xlink:href="#389"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="6">
      <gml:Face rcr:floors="3" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#390" rcr:neighbour="60"/>
        <gml:directedEdge orientation="+" xlink:href="#391"/>
        <gml:directedEdge orientation="+" xlink:href="#392"/>
        <gml:directedEdge orientation="+" xlink:href="#393"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="7">
      <gml:Face rcr:floors="2" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#394" rcr:neighbour="61"/>
        <gml:directedEdge orientation="+" xlink:href="#395"/>
        <gml:directedEdge orientation="+" xlink:href="#396"/>
        <gml:directedEdge orientation="+" xlink:href="#397"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="8">
      <gml:Face rcr:floors="3" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#398" rcr:neighbour="62"/>
        <gml:directedEdge orientation="+" xlink:href="#399"/>
        <gml:directedEdge orientation="+" xlink:href="#400"/>
        <gml:directedEdge orientation="+" xlink:href="#401"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="9">
      <gml:Face rcr:floors="3" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#402" rcr:neighbour="63"/>
        <gml:directedEdge orientation="+" xlink:href="#403"/>
        <gml:directedEdge orientation="+" xlink:href="#404"/>
        <gml:directedEdge orientation="+" xlink:href="#405"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="10">
      <gml:Face rcr:floors="3" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#406" rcr:neighbour="64"/>
        <gml:directedEdge orientation="+" xlink:href="#407"/>
        <gml:directedEdge orientation="+" xlink:href="#408"/>
        <gml:directedEdge orientation="+" xlink:href="#409"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="11">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#410" rcr:neighbour="55"/>
        <gml:directedEdge orientation="+" xlink:href="#411"/>
        <gml:directedEdge orientation="+" xlink:href="#412"/>
        <gml:directedEdge orientation="+" xlink:href="#413"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="12">
      <gml:Face rcr:floors="3" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#414" rcr:neighbour="56"/>
        <gml:directedEdge orientation="+" xlink:href="#415"/>
        <gml:directedEdge orientation="+" xlink:href="#416"/>
        <gml:directedEdge orientation="+" xlink:href="#417"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="13">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#418" rcr:neighbour="57"/>
        <gml:directedEdge orientation="+" xlink:href="#419"/>
        <gml:directedEdge orientation="+" xlink:href="#420"/>
        <gml:directedEdge orientation="+" xlink:href="#421"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="14">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#422" rcr:neighbour="58"/>
        <gml:directedEdge orientation="+" xlink:href="#423"/>
        <gml:directedEdge orientation="+" xlink:href="#424"/>
        <gml:directedEdge orientation="+" xlink:href="#425"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="15">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#426" rcr:neighbour="59"/>
        <gml:directedEdge orientation="+" xlink:href="#427"/>
        <gml:directedEdge orientation="+" xlink:href="#428"/>
        <gml:directedEdge orientation="+" xlink:href="#429"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="16">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#430" rcr:neighbour="65"/>
        <gml:directedEdge orientation="+" xlink:href="#431"/>
        <gml:directedEdge orientation="+" xlink:href="#432"/>
        <gml:directedEdge orientation="+" xlink:href="#433"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="17">
      <gml:Face rcr:floors="3" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#434" rcr:neighbour="66"/>
        <gml:directedEdge orientation="+" xlink:href="#435"/>
        <gml:directedEdge orientation="+" xlink:href="#436"/>
        <gml:directedEdge orientation="+" xlink:href="#437"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="18">
      <gml:Face rcr:floors="3" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#438" rcr:neighbour="67"/>
        <gml:directedEdge orientation="+" xlink:href="#439"/>
        <gml:directedEdge orientation="+" xlink:href="#440"/>
        <gml:directedEdge orientation="+" xlink:href="#441"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="19">
      <gml:Face rcr:floors="3" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#442" rcr:neighbour="68"/>
        <gml:directedEdge orientation="+" xlink:href="#443"/>
        <gml:directedEdge orientation="+" xlink:href="#444"/>
        <gml:directedEdge orientation="+" xlink:href="#445"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="20">
      <gml:Face rcr:floors="2" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#446" rcr:neighbour="69"/>
        <gml:directedEdge orientation="+" xlink:href="#447"/>
        <gml:directedEdge orientation="+" xlink:href="#448"/>
        <gml:directedEdge orientation="+" xlink:href="#449"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="21">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#450" rcr:neighbour="60"/>
        <gml:directedEdge orientation="+" xlink:href="#451"/>
        <gml:directedEdge orientation="+" xlink:href="#452"/>
        <gml:directedEdge orientation="+" xlink:href="#453"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="22">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#454" rcr:neighbour="61"/>
        <gml:directedEdge orientation="+" xlink:href="#455"/>
        <gml:directedEdge orientation="+" xlink:href="#456"/>
        <gml:directedEdge orientation="+" xlink:href="#457"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="23">
      <gml:Face rcr:floors="2" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#458" rcr:neighbour="62"/>
        <gml:directedEdge orientation="+" xlink:href="#459"/>
        <gml:directedEdge orientation="+" xlink:href="#460"/>
        <gml:directedEdge orientation="+" xlink:href="#461"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="24">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#462" rcr:neighbour="63"/>
        <gml:directedEdge orientation="+" xlink:href="#463"/>
        <gml:directedEdge orientation="+" xlink:href="#464"/>
        <gml:directedEdge orientation="+" xlink:href="#465"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="25">
      <gml:Face rcr:floors="3" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#466" rcr:neighbour="64"/>
        <gml:directedEdge orientation="+" xlink:href="#467"/>
        <gml:directedEdge orientation="+" xlink:href="#468"/>
        <gml:directedEdge orientation="+" xlink:href="#469"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="26">
      <gml:Face rcr:floors="3" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#470" rcr:neighbour="70"/>
        <gml:directedEdge orientation="+" xlink:href="#471"/>
        <gml:directedEdge orientation="+" xlink:href="#472"/>
        <gml:directedEdge orientation="+" xlink:href="#473"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="27">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#474" rcr:neighbour="71"/>
        <gml:directedEdge orientation="+" xlink:href="#475"/>
        <gml:directedEdge orientation="+" xlink:href="#476"/>
        <gml:directedEdge orientation="+" xlink:href="#477"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="28">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#478" rcr:neighbour="72"/>
        <gml:directedEdge orientation="+" xlink:href="#479"/>
        <gml:directedEdge orientation="+" xlink:href="#480"/>
        <gml:directedEdge orientation="+" xlink:href="#481"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="29">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#482" rcr:neighbour="73"/>
        <gml:directedEdge orientation="+" xlink:href="#483"/>
        <gml:directedEdge orientation="+" xlink:href="#484"/>
        <gml:directedEdge orientation="+" xlink:href="#485"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="30">
      <gml:Face rcr:floors="3" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#486" rcr:neighbour="74"/>
        <gml:directedEdge orientation="+" xlink:href="#487"/>
        <gml:directedEdge orientation="+" xlink:href="#488"/>
        <gml:directedEdge orientation="+" xlink:href="#489"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="31">
      <gml:Face rcr:floors="3" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#490" rcr:neighbour="65"/>
        <gml:directedEdge orientation="+" xlink:href="#491"/>
        <gml:directedEdge orientation="+" xlink:href="#492"/>
        <gml:directedEdge orientation="+" xlink:href="#493"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="32">
      <gml:Face rcr:floors="2" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#494" rcr:neighbour="66"/>
        <gml:directedEdge orientation="+" xlink:href="#495"/>
        <gml:directedEdge orientation="+" xlink:href="#496"/>
        <gml:directedEdge orientation="+" xlink:href="#497"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="33">
      <gml:Face rcr:floors="2" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#498" rcr:neighbour="67"/>
        <gml:directedEdge orientation="+" xlink:href="#499"/>
        <gml:directedEdge orientation="+" xlink:href="#500"/>
        <gml:directedEdge orientation="+" xlink:href="#501"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="34">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#502" rcr:neighbour="68"/>
        <gml:directedEdge orientation="+" xlink:href="#503"/>
        <gml:directedEdge orientation="+" xlink:href="#504"/>
        <gml:directedEdge orientation="+" xlink:href="#505"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="35">
      <gml:Face rcr:floors="3" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#506" rcr:neighbour="69"/>
        <gml:directedEdge orientation="+" xlink:href="#507"/>
        <gml:directedEdge orientation="+" xlink:href="#508"/>
        <gml:directedEdge orientation="+" xlink:href="#509"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="36">
      <gml:Face rcr:floors="3" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#510" rcr:neighbour="75"/>
        <gml:directedEdge orientation="+" xlink:href="#511"/>
        <gml:directedEdge orientation="+" xlink:href="#512"/>
        <gml:directedEdge orientation="+" xlink:href="#513"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="37">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#514" rcr:neighbour="76"/>
        <gml:directedEdge orientation="+" xlink:href="#515"/>
        <gml:directedEdge orientation="+" xlink:href="#516"/>
        <gml:directedEdge orientation="+" xlink:href="#517"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="38">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#518" rcr:neighbour="77"/>
        <gml:directedEdge orientation="+" xlink:href="#519"/>
        <gml:directedEdge orientation="+" xlink:href="#520"/>
        <gml:directedEdge orientation="+" xlink:href="#521"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="39">
      <gml:Face rcr:floors="2" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#522" rcr:neighbour="78"/>
        <gml:directedEdge orientation="+" xlink:href="#523"/>
        <gml:directedEdge orientation="+" xlink:href="#524"/>
        <gml:directedEdge orientation="+" xlink:href="#525"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="40">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#526" rcr:neighbour="79"/>
        <gml:directedEdge orientation="+" xlink:href="#527"/>
        <gml:directedEdge orientation="+" xlink:href="#528"/>
        <gml:directedEdge orientation="+" xlink:href="#529"/>
      </gml:Face>
    </rcr:building>
  </rcr:buildinglist>
  <rcr:roadlist>
    <rcr:road gml:id="41">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#530"/>
        <gml:directedEdge orientation="+" xlink:href="#531" rcr:neighbour="50"/>
        <gml:directedEdge orientation="+" xlink:href="#532" rcr:neighbour="80"/>
        <gml:directedEdge orientation="+" xlink:href="#533"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="42">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#534"/>
        <gml:directedEdge orientation="+" xlink:href="#535" rcr:neighbour="55"/>
        <gml:directedEdge orientation="+" xlink:href="#536" rcr:neighbour="81"/>
        <gml:directedEdge orientation="+" xlink:href="#537" rcr:neighbour="54"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="43">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#538"/>
        <gml:directedEdge orientation="+" xlink:href="#539"/>
        <gml:directedEdge orientation="+" xlink:href="#540" rcr:neighbour="82"/>
        <gml:directedEdge orientation="+" xlink:href="#541" rcr:neighbour="59"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="44">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#542" rcr:neighbour="80"/>
        <gml:directedEdge orientation="+" xlink:href="#543" rcr:neighbour="60"/>
        <gml:directedEdge orientation="+" xlink:href="#544" rcr:neighbour="83"/>
        <gml:directedEdge orientation="+" xlink:href="#545"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="45">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#546" rcr:neighbour="81"/>
        <gml:directedEdge orientation="+" xlink:href="#547" rcr:neighbour="65"/>
        <gml:directedEdge orientation="+" xlink:href="#548" rcr:neighbour="84"/>
        <gml:directedEdge orientation="+" xlink:href="#549" rcr:neighbour="64"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="46">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#550" rcr:neighbour="82"/>
        <gml:directedEdge orientation="+" xlink:href="#551"/>
        <gml:directedEdge orientation="+" xlink:href="#552" rcr:neighbour="85"/>
        <gml:directedEdge orientation="+" xlink:href="#553" rcr:neighbour="69"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="47">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#554" rcr:neighbour="83"/>
        <gml:directedEdge orientation="+" xlink:href="#555" rcr:neighbour="70"/>
        <gml:directedEdge orientation="+" xlink:href="#556"/>
        <gml:directedEdge orientation="+" xlink:href="#557"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="48">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#558" rcr:neighbour="84"/>
        <gml:directedEdge orientation="+" xlink:href="#559" rcr:neighbour="75"/>
        <gml:directedEdge orientation="+" xlink:href="#560"/>
        <gml:directedEdge orientation="+" xlink:href="#561" rcr:neighbour="74"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="49">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#562" rcr:neighbour="85"/>
        <gml:directedEdge orientation="+" xlink:href="#563"/>
        <gml:directedEdge orientation="+" xlink:href="#564"/>
        <gml:directedEdge orientation="+" xlink:href="#565" rcr:neighbour="79"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="50">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#566"/>
        <gml:directedEdge orientation="+" xlink:href="#567"/>
        <gml:directedEdge orientation="+" xlink:href="#568"/>
        <gml:directedEdge orientation="+" xlink:href="#569" rcr:neighbour="51"/>
        <gml:directedEdge orientation="+" xlink:href="#570"/>
        <gml:directedEdge orientation="-" xlink:href="#370" rcr:neighbour="1"/>
        <gml:directedEdge orientation="+" xlink:href="#571"/>
        <gml:directedEdge orientation="-" xlink:href="#531" rcr:neighbour="41"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="51">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#572"/>
        <gml:directedEdge orientation="+" xlink:href="#573"/>
        <gml:directedEdge orientation="+" xlink:href="#574"/>
        <gml:directedEdge orientation="+" xlink:href="#575" rcr:neighbour="52"/>
        <gml:directedEdge orientation="+" xlink:href="#576"/>
        <gml:directedEdge orientation="-" xlink:href="#374" rcr:neighbour="2"/>
        <gml:directedEdge orientation="+" xlink:href="#577"/>
        <gml:directedEdge orientation="-" xlink:href="#569" rcr:neighbour="50"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="52">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#578"/>
        <gml:directedEdge orientation="+" xlink:href="#579"/>
        <gml:directedEdge orientation="+" xlink:href="#580"/>
        <gml:directedEdge orientation="+" xlink:href="#581" rcr:neighbour="53"/>
        <gml:directedEdge orientation="+" xlink:href="#582"/>
        <gml:directedEdge orientation="-" xlink:href="#378" rcr:neighbour="3"/>
        <gml:directedEdge orientation="+" xlink:href="#583"/>
        <gml:directedEdge orientation="-" xlink:href="#575" rcr:neighbour="51"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="53">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#584"/>
        <gml:directedEdge orientation="+" xlink:href="#585"/>
        <gml:directedEdge orientation="+" xlink:href="#586"/>
        <gml:directedEdge orientation="+" xlink:href="#587" rcr:neighbour="54"/>
        <gml:directedEdge orientation="+" xlink:href="#588"/>
        <gml:directedEdge orientation="-" xlink:href="#382" rcr:neighbour="4"/>
        <gml:directedEdge orientation="+" xlink:href="#589"/>
        <gml:directedEdge orientation="-" xlink:href="#581" rcr:neighbour="52"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="54">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#590"/>
        <gml:directedEdge orientation="+" xlink:href="#591"/>
        <gml:directedEdge orientation="+" xlink:href="#592"/>
        <gml:directedEdge orientation="-" xlink:href="#537" rcr:neighbour="42"/>
        <gml:directedEdge orientation="+" xlink:href="#593"/>
        <gml:directedEdge orientation="-" xlink:href="#386" rcr:neighbour="5"/>
        <gml:directedEdge orientation="+" xlink:href="#594"/>
        <gml:directedEdge orientation="-" xlink:href="#587" rcr:neighbour="53"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="55">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#595"/>
        <gml:directedEdge orientation="+" xlink:href="#596"/>
        <gml:directedEdge orientation="+" xlink:href="#597"/>
        <gml:directedEdge orientation="+" xlink:href="#598" rcr:neighbour="56"/>
        <gml:directedEdge orientation="+" xlink:href="#599"/>
        <gml:directedEdge orientation="-" xlink:href="#410" rcr:neighbour="11"/>
        <gml:directedEdge orientation="+" xlink:href="#600"/>
        <gml:directedEdge orientation="-" xlink:href="#535" rcr:neighbour="42"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="56">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#601"/>
        <gml:directedEdge orientation="+" xlink:href="#602"/>
        <gml:directedEdge orientation="+" xlink:href="#603"/>
        <gml:directedEdge orientation="+" xlink:href="#604" rcr:neighbour="57"/>
        <gml:directedEdge orientation="+" xlink:href="#605"/>
        <gml:directedEdge orientation="-" xlink:href="#414" rcr:neighbour="12"/>
        <gml:directedEdge orientation="+" xlink:href="#606"/>
        <gml:directedEdge orientation="-" xlink:href="#598" rcr:neighbour="55"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="57">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#607"/>
        <gml:directedEdge orientation="+" xlink:href="#608"/>
        <gml:directedEdge orientation="+" xlink:href="#609"/>
        <gml:directedEdge orientation="+" xlink:href="#610" rcr:neighbour="58"/>
        <gml:directedEdge orientation="+" xlink:href="#611"/>
        <gml:directedEdge orientation="-" xlink:href="#418" rcr:neighbour="13"/>
        <gml:directedEdge orientation="+" xlink:href="#612"/>
        <gml:directedEdge orientation="-" xlink:href="#604" rcr:neighbour="56"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="58">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#613"/>
        <gml:directedEdge orientation="+" xlink:href="#614"/>
        <gml:directedEdge orientation="+" xlink:href="#615"/>
        <gml:directedEdge orientation="+" xlink:href="#616" rcr:neighbour="59"/>
        <gml:directedEdge orientation="+" xlink:href="#617"/>
        <gml:directedEdge orientation="-" xlink:href="#422" rcr:neighbour="14"/>
        <gml:directedEdge orientation="+" xlink:href="#618"/>
        <gml:directedEdge orientation="-" xlink:href="#610" rcr:neighbour="57"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="59">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#619"/>
        <gml:directedEdge orientation="+" xlink:href="#620"/>
        <gml:directedEdge orientation="+" xlink:href="#621"/>
        <gml:directedEdge orientation="-" xlink:href="#541" rcr:neighbour="43"/>
        <gml:directedEdge orientation="+" xlink:href="#622"/>
        <gml:directedEdge orientation="-" xlink:href="#426" rcr:neighbour="15"/>
        <gml:directedEdge orientation="+" xlink:href="#623"/>
        <gml:directedEdge orientation="-" xlink:href="#616" rcr:neighbour="58"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="60">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#624"/>
        <gml:directedEdge orientation="-" xlink:href="#390" rcr:neighbour="6"/>
        <gml:directedEdge orientation="+" xlink:href="#625"/>
        <gml:directedEdge orientation="+" xlink:href="#626" rcr:neighbour="61"/>
        <gml:directedEdge orientation="+" xlink:href="#627"/>
        <gml:directedEdge orientation="-" xlink:href="#450" rcr:neighbour="21"/>
        <gml:directedEdge orientation="+" xlink:href="#628"/>
        <gml:directedEdge orientation="-" xlink:href="#543" rcr:neighbour="44"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="61">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#629"/>
        <gml:directedEdge orientation="-" xlink:href="#394" rcr:neighbour="7"/>
        <gml:directedEdge orientation="+" xlink:href="#630"/>
        <gml:directedEdge orientation="+" xlink:href="#631" rcr:neighbour="62"/>
        <gml:directedEdge orientation="+" xlink:href="#632"/>
        <gml:directedEdge orientation="-" xlink:href="#454" rcr:neighbour="22"/>
        <gml:directedEdge orientation="+" xlink:href="#633"/>
        <gml:directedEdge orientation="-" xlink:href="#626" rcr:neighbour="60"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="62">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#634"/>
        <gml:directedEdge orientation="-" xlink:href="#398" rcr:neighbour="8"/>
        <gml:directedEdge orientation="+" xlink:href="#635"/>
        <gml:directedEdge orientation="+" xlink:href="#636" rcr:neighbour="63"/>
        <gml:directedEdge orientation="+" xlink:href="#637"/>
        <gml:directedEdge orientation="-" xlink:href="#458" rcr:neighbour="23"/>
        <gml:directedEdge orientation="+" xlink:href="#638"/>
        <gml:directedEdge orientation="-" xlink:href="#631" rcr:neighbour="61"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="63">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#639"/>
        <gml:directedEdge orientation="-" xlink:href="#402" rcr:neighbour="9"/>
        <gml:directedEdge orientation="+" xlink:href="#640"/>
        <gml:directedEdge orientation="+" xlink:href="#641" rcr:neighbour="64"/>
        <gml:directedEdge orientation="+" xlink:href="#642"/>
        <gml:directedEdge orientation="-" xlink:href="#462" rcr:neighbour="24"/>
        <gml:directedEdge orientation="+" xlink:href="#643"/>
        <gml:directedEdge orientation="-" xlink:href="#636" rcr:neighbour="62"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="64">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#644"/>
        <gml:directedEdge orientation="-" xlink:href="#406" rcr:neighbour="10"/>
        <gml:directedEdge orientation="+" xlink:href="#645"/>
        <gml:directedEdge orientation="-" xlink:href="#549" rcr:neighbour="45"/>
        <gml:directedEdge orientation="+" xlink:href="#646"/>
        <gml:directedEdge orientation="-" xlink:href="#466" rcr:neighbour="25"/>
        <gml:directedEdge orientation="+" xlink:href="#647"/>
        <gml:directedEdge orientation="-" xlink:href="#641" rcr:neighbour="63"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="65">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#648"/>
        <gml:directedEdge orientation="-" xlink:href="#430" rcr:neighbour="16"/>
        <gml:directedEdge orientation="+" xlink:href="#649"/>
        <gml:directedEdge orientation="+" xlink:href="#650" rcr:neighbour="66"/>
        <gml:directedEdge orientation="+" xlink:href="#651"/>
        <gml:directedEdge orientation="-" xlink:href="#490" rcr:neighbour="31"/>
        <gml:directedEdge orientation="+" xlink:href="#652"/>
        <gml:directedEdge orientation="-" xlink:href="#547" rcr:neighbour="45"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="66">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#653"/>
        <gml:directedEdge orientation="-" xlink:href="#434" rcr:neighbour="17"/>
        <gml:directedEdge orientation="+" xlink:href="#654"/>
        <gml:directedEdge orientation="+" xlink:href="#655" rcr:neighbour="67"/>
        <gml:directedEdge orientation="+" xlink:href="#656"/>
        <gml:directedEdge orientation="-" xlink:href="#494" rcr:neighbour="32"/>
        <gml:directedEdge orientation="+" xlink:href="#657"/>
        <gml:directedEdge orientation="-" xlink:href="#650" rcr:neighbour="65"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="67">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#658"/>
        <gml:directedEdge orientation="-" xlink:href="#438" rcr:neighbour="18"/>
        <gml:directedEdge orientation="+" xlink:href="#659"/>
        <gml:directedEdge orientation="+" xlink:href="#660" rcr:neighbour="68"/>
        <gml:directedEdge orientation="+" xlink:href="#661"/>
        <gml:directedEdge orientation="-" xlink:href="#498" rcr:neighbour="33"/>
        <gml:directedEdge orientation="+" xlink:href="#662"/>
        <gml:directedEdge orientation="-" xlink:href="#655" rcr:neighbour="66"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="68">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#663"/>
        <gml:directedEdge orientation="-" xlink:href="#442" rcr:neighbour="19"/>
        <gml:directedEdge orientation="+" xlink:href="#664"/>
        <gml:directedEdge orientation="+" xlink:href="#665" rcr:neighbour="69"/>
        <gml:directedEdge orientation="+" xlink:href="#666"/>
        <gml:directedEdge orientation="-" xlink:href="#502" rcr:neighbour="34"/>
        <gml:directedEdge orientation="+" xlink:href="#667"/>
        <gml:directedEdge orientation="-" xlink:href="#660" rcr:neighbour="67"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="69">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#668"/>
        <gml:directedEdge orientation="-" xlink:href="#446" rcr:neighbour="20"/>
        <gml:directedEdge orientation="+" xlink:href="#669"/>
        <gml:directedEdge orientation="-" xlink:href="#553" rcr:neighbour="46"/>
        <gml:directedEdge orientation="+" xlink:href="#670"/>
        <gml:directedEdge orientation="-" xlink:href="#506" rcr:neighbour="35"/>
        <gml:directedEdge orientation="+" xlink:href="#671"/>
        <gml:directedEdge orientation="-" xlink:href="#665" rcr:neighbour="68"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="70">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#672"/>
        <gml:directedEdge orientation="-" xlink:href="#470" rcr:neighbour="26"/>
        <gml:directedEdge orientation="+" xlink:href="#673"/>
        <gml:directedEdge orientation="+" xlink:href="#674" rcr:neighbour="71"/>
        <gml:directedEdge orientation="+" xlink:href="#675"/>
        <gml:directedEdge orientation="+" xlink:href="#676"/>
        <gml:directedEdge orientation="+" xlink:href="#677"/>
        <gml:directedEdge orientation="-" xlink:href="#555" rcr:neighbour="47"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="71">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#678"/>
        <gml:directedEdge orientation="-" xlink:href="#474" rcr:neighbour="27"/>
        <gml:directedEdge orientation="+" xlink:href="#679"/>
        <gml:directedEdge orientation="+" xlink:href="#680" rcr:neighbour="72"/>
        <gml:directedEdge orientation="+" xlink:href="#681"/>
        <gml:directedEdge orientation="+" xlink:href="#682"/>
        <gml:directedEdge orientation="+" xlink:href="#683"/>
        <gml:directedEdge orientation="-" xlink:href="#674" rcr:neighbour="70"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="72">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#684"/>
        <gml:directedEdge orientation="-" xlink:href="#478" rcr:neighbour="28"/>
        <gml:directedEdge orientation="+" xlink:href="#685"/>
        <gml:directedEdge orientation="+" xlink:href="#686" rcr:neighbour="73"/>
        <gml:directedEdge orientation="+" xlink:href="#687"/>
        <gml:directedEdge orientation="+" xlink:href="#688"/>
        <gml:directedEdge orientation="+" xlink:href="#689"/>
        <gml:directedEdge orientation="-" xlink:href="#680" rcr:neighbour="71"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="73">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#690"/>
        <gml:directedEdge orientation="-" xlink:href="#482" rcr:neighbour="29"/>
        <gml:directedEdge orientation="+" xlink:href="#691"/>
        <gml:directedEdge orientation="+" xlink:href="#692" rcr:neighbour="74"/>
        <gml:directedEdge orientation="+" xlink:href="#693"/>
        <gml:directedEdge orientation="+" xlink:href="#694"/>
        <gml:directedEdge orientation="+" xlink:href="#695"/>
        <gml:directedEdge orientation="-" xlink:href="#686" rcr:neighbour="72"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="74">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#696"/>
        <gml:directedEdge orientation="-" xlink:href="#486" rcr:neighbour="30"/>
        <gml:directedEdge orientation="+" xlink:href="#697"/>
        <gml:directedEdge orientation="-" xlink:href="#561" rcr:neighbour="48"/>
        <gml:directedEdge orientation="+" xlink:href="#698"/>
        <gml:directedEdge orientation="+" xlink:href="#699"/>
        <gml:directedEdge orientation="+" xlink:href="#700"/>
        <gml:directedEdge orientation="-" xlink:href="#692" rcr:neighbour="73"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="75">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#701"/>
        <gml:directedEdge orientation="-" xlink:href="#510" rcr:neighbour="36"/>
        <gml:directedEdge orientation="+" xlink:href="#702"/>
        <gml:directedEdge orientation="+" xlink:href="#703" rcr:neighbour="76"/>
        <gml:directedEdge orientation="+" xlink:href="#704"/>
        <gml:directedEdge orientation="+" xlink:href="#705"/>
        <gml:directedEdge orientation="+" xlink:href="#706"/>
        <gml:directedEdge orientation="-" xlink:href="#559" rcr:neighbour="48"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="76">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#707"/>
        <gml:directedEdge orientation="-" xlink:href="#514" rcr:neighbour="37"/>
        <gml:directedEdge orientation="+" xlink:href="#708"/>
        <gml:directedEdge orientation="+" xlink:href="#709" rcr:neighbour="77"/>
        <gml:directedEdge orientation="+" xlink:href="#710"/>
        <gml:directedEdge orientation="+" xlink:href="#711"/>
        <gml:directedEdge orientation="+" xlink:href="#712"/>
        <gml:directedEdge orientation="-" xlink:href="#703" rcr:neighbour="75"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="77">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#713"/>
        <gml:directedEdge orientation="-" xlink:href="#518" rcr:neighbour="38"/>
        <gml:directedEdge orientation="+" xlink:href="#714"/>
        <gml:directedEdge orientation="+" xlink:href="#715" rcr:neighbour="78"/>
        <gml:directedEdge orientation="+" xlink:href="#716"/>
        <gml:directedEdge orientation="+" xlink:href="#717"/>
        <gml:directedEdge orientation="+" xlink:href="#718"/>
        <gml:directedEdge orientation="-" xlink:href="#709" rcr:neighbour="76"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="78">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#719"/>
        <gml:directedEdge orientation="-" xlink:href="#522" rcr:neighbour="39"/>
        <gml:directedEdge orientation="+" xlink:href="#720"/>
        <gml:directedEdge orientation="+" xlink:href="#721" rcr:neighbour="79"/>
        <gml:directedEdge orientation="+" xlink:href="#722"/>
        <gml:directedEdge orientation="+" xlink:href="#723"/>
        <gml:directedEdge orientation="+" xlink:href="#724"/>
        <gml:directedEdge orientation="-" xlink:href="#715" rcr:neighbour="77"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="79">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#725"/>
        <gml:directedEdge orientation="-" xlink:href="#526" rcr:neighbour="40"/>
        <gml:directedEdge orientation="+" xlink:href="#726"/>
        <gml:directedEdge orientation="-" xlink:href="#565" rcr:neighbour="49"/>
        <gml:directedEdge orientation="+" xlink:href="#727"/>
        <gml:directedEdge orientation="+" xlink:href="#728"/>
        <gml:directedEdge orientation="+" xlink:href="#729"/>
        <gml:directedEdge orientation="-" xlink:href="#721" rcr:neighbour="78"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="80">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#532" rcr:neighbour="41"/>
        <gml:directedEdge orientation="+" xlink:href="#730"/>
        <gml:directedEdge orientation="-" xlink:href="#542" rcr:neighbour="44"/>
        <gml:directedEdge orientation="+" xlink:href="#731"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="81">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#536" rcr:neighbour="42"/>
        <gml:directedEdge orientation="+" xlink:href="#732"/>
        <gml:directedEdge orientation="-" xlink:href="#546" rcr:neighbour="45"/>
        <gml:directedEdge orientation="+" xlink:href="#733"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="82">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#540" rcr:neighbour="43"/>
        <gml:directedEdge orientation="+" xlink:href="#734"/>
        <gml:directedEdge orientation="-" xlink:href="#550" rcr:neighbour="46"/>
        <gml:directedEdge orientation="+" xlink:href="#735"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="83">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#544" rcr:neighbour="44"/>
        <gml:directedEdge orientation="+" xlink:href="#736"/>
        <gml:directedEdge orientation="-" xlink:href="#554" rcr:neighbour="47"/>
        <gml:directedEdge orientation="+" xlink:href="#737"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="84">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#548" rcr:neighbour="45"/>
        <gml:directedEdge orientation="+" xlink:href="#738"/>
        <gml:directedEdge orientation="-" xlink:href="#558" rcr:neighbour="48"/>
        <gml:directedEdge orientation="+" xlink:href="#739"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="85">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#552" rcr:neighbour="46"/>
        <gml:directedEdge orientation="+" xlink:href="#740"/>
        <gml:directedEdge orientation="-" xlink:href="#562" rcr:neighbour="49"/>
        <gml:directedEdge orientation="+" xlink:href="#741"/>
      </gml:Face>
    </rcr:road>
  </rcr:roadlist>
  <rcr:spacelist/>
</rcr:map>
