<?xml version="1.0" encoding="UTF-8"?>
<!--
  12-1/4in rotary BHA with shock sub and agitator-type axial vibration tool
  (WITSML 2.0 Tubular). Components are written BIT FIRST, Sequence 1 = bit.
  WITSML has no agitator component type: the agitator is TypeTubularComponent
  'other' with a Description. Shock-sub spring rate is in AxialStiffness (lbf/in).
  Lengths in ft, diameters in in, linear weights in lbm/ft.
-->
<Tubular xmlns="http://www.energistics.org/energyml/data/witsmlv2"
         xmlns:eml="http://www.energistics.org/energyml/data/commonv2"
         uuid="a47c9e10-3b2d-4f6a-9c8e-5d1f0b7e2c64" schemaVersion="2.0" existenceKind="planned">
  <eml:Citation>
    <eml:Title>BHA #2 - 12-1/4in rotary with shock sub and agitator</eml:Title>
    <eml:Originator>Drilling Engineering</eml:Originator>
    <eml:Creation>2024-03-02T14:05:00Z</eml:Creation>
    <eml:Format>Example Operator:BHA Planner 4.2/xml</eml:Format>
    <eml:Description>Rotary assembly: PDC bit, near-bit stabilizer, shock sub, agitator, three string stabilizers (12-1/8in), MWD, 8in collars, jar, 5in HWDP and 5in S-135 drill pipe.</eml:Description>
  </eml:Citation>
  <TypeTubularAssy>drilling</TypeTubularAssy>
  <ValveFloat>true</ValveFloat>
  <SourceNuclear>false</SourceNuclear>
  <DiaHoleAssy uom="in">12.25</DiaHoleAssy>
  <!-- Sequence 1: 12-1/4in PDC bit, 7 blades, 19 mm cutters, 6-5/8 REG pin -->
  <TubularComponent uid="tc-bit">
    <TypeTubularComponent>bit PDC fixed cutter</TypeTubularComponent>
    <Sequence>1</Sequence>
    <Description>12-1/4in PDC bit, 7 blades, 19 mm cutters, 6-5/8 REG pin</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">12.25</Od>
    <Len uom="ft">1.3</Len>
    <TypeMaterial>steel</TypeMaterial>
    <Vendor>Generic Bits</Vendor>
    <Model>PDC719</Model>
    <AreaNozzleFlow uom="in2">0.907</AreaNozzleFlow>
    <Connection uid="tc-bit-c1">
      <Od uom="in">8.0</Od>
      <TypeThread>6-5/8 REG</TypeThread>
      <Position>top</Position>
    </Connection>
    <BitRecord uid="br-1">
      <NumBit>2</NumBit>
      <DiaBit uom="in">12.25</DiaBit>
      <Manufacturer>Generic Bits</Manufacturer>
      <TypeBit>PDC</TypeBit>
      <CodeIADC>M223</CodeIADC>
    </BitRecord>
    <Nozzle uid="tc-bit-nz1">
      <Index>1</Index>
      <DiaNozzle uom="in">0.40625</DiaNozzle>
      <TypeNozzle>normal</TypeNozzle>
    </Nozzle>
    <Nozzle uid="tc-bit-nz2">
      <Index>2</Index>
      <DiaNozzle uom="in">0.40625</DiaNozzle>
      <TypeNozzle>normal</TypeNozzle>
    </Nozzle>
    <Nozzle uid="tc-bit-nz3">
      <Index>3</Index>
      <DiaNozzle uom="in">0.40625</DiaNozzle>
      <TypeNozzle>normal</TypeNozzle>
    </Nozzle>
    <Nozzle uid="tc-bit-nz4">
      <Index>4</Index>
      <DiaNozzle uom="in">0.40625</DiaNozzle>
      <TypeNozzle>normal</TypeNozzle>
    </Nozzle>
    <Nozzle uid="tc-bit-nz5">
      <Index>5</Index>
      <DiaNozzle uom="in">0.40625</DiaNozzle>
      <TypeNozzle>normal</TypeNozzle>
    </Nozzle>
    <Nozzle uid="tc-bit-nz6">
      <Index>6</Index>
      <DiaNozzle uom="in">0.40625</DiaNozzle>
      <TypeNozzle>normal</TypeNozzle>
    </Nozzle>
    <Nozzle uid="tc-bit-nz7">
      <Index>7</Index>
      <DiaNozzle uom="in">0.40625</DiaNozzle>
      <TypeNozzle>normal</TypeNozzle>
    </Nozzle>
  </TubularComponent>
  <!-- Sequence 2: Near-bit stabilizer 12-1/8in, integral spiral blades, box x box -->
  <TubularComponent uid="tc-nbs">
    <TypeTubularComponent>stabilizer near bit</TypeTubularComponent>
    <Sequence>2</Sequence>
    <Description>Near-bit stabilizer 12-1/8in, integral spiral blades, box x box</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">8.0</Od>
    <OdMx uom="in">12.125</OdMx>
    <Len uom="ft">6.0</Len>
    <WtPerLen uom="lbm/ft">160.0</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
    <Stabilizer uid="st-nbs">
      <LenBlade uom="ft">2.0</LenBlade>
      <LenBladeGauge uom="ft">1.5</LenBladeGauge>
      <OdBladeMx uom="in">12.125</OdBladeMx>
      <OdBladeMn uom="in">12.0</OdBladeMn>
      <DistBladeBot uom="ft">1.5</DistBladeBot>
      <ShapeBlade>spiral</ShapeBlade>
      <TypeBlade>integral</TypeBlade>
    </Stabilizer>
  </TubularComponent>
  <!-- Sequence 3: 8in shock sub (spring element), dampens axial vibration -->
  <TubularComponent uid="tc-shock">
    <TypeTubularComponent>sub-shock</TypeTubularComponent>
    <Sequence>3</Sequence>
    <Description>8in shock sub (spring element), dampens axial vibration</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">8.0</Od>
    <Len uom="ft">12.0</Len>
    <WtPerLen uom="lbm/ft">150.0</WtPerLen>
    <AxialStiffness uom="lbf/in">28500</AxialStiffness>
    <TypeMaterial>steel</TypeMaterial>
    <Vendor>Generic Downhole</Vendor>
    <Model>SS-800</Model>
  </TubularComponent>
  <!-- Sequence 4: Agitator (axial vibration tool), 18 Hz at 600 gpm -->
  <TubularComponent uid="tc-agit">
    <TypeTubularComponent>other</TypeTubularComponent>
    <Sequence>4</Sequence>
    <Description>Agitator (axial vibration tool), 18 Hz at 600 gpm</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">8.0</Od>
    <Len uom="ft">15.0</Len>
    <WtPerLen uom="lbm/ft">150.0</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
    <Vendor>NOV</Vendor>
    <Model>Agitator 8in</Model>
  </TubularComponent>
  <!-- Sequence 5: String stabilizer 12-1/8in, integral spiral blades -->
  <TubularComponent uid="tc-ss1">
    <TypeTubularComponent>stabilizer string</TypeTubularComponent>
    <Sequence>5</Sequence>
    <Description>String stabilizer 12-1/8in, integral spiral blades</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">8.0</Od>
    <OdMx uom="in">12.125</OdMx>
    <Len uom="ft">6.0</Len>
    <WtPerLen uom="lbm/ft">160.0</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
    <Stabilizer uid="st-ss1">
      <LenBlade uom="ft">2.0</LenBlade>
      <LenBladeGauge uom="ft">1.5</LenBladeGauge>
      <OdBladeMx uom="in">12.125</OdBladeMx>
      <OdBladeMn uom="in">12.0</OdBladeMn>
      <DistBladeBot uom="ft">2.0</DistBladeBot>
      <ShapeBlade>spiral</ShapeBlade>
      <TypeBlade>integral</TypeBlade>
    </Stabilizer>
  </TubularComponent>
  <!-- Sequence 6: 3 x drill collar 8in x 2-13/16in, 6-5/8 REG, spiral -->
  <TubularComponent uid="tc-dc1">
    <TypeTubularComponent>drill collar</TypeTubularComponent>
    <Sequence>6</Sequence>
    <Description>3 x drill collar 8in x 2-13/16in, 6-5/8 REG, spiral</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">8.0</Od>
    <Len uom="ft">90.0</Len>
    <LenJointAv uom="ft">30.0</LenJointAv>
    <NumJointStand>3</NumJointStand>
    <WtPerLen uom="lbm/ft">149.8</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
  </TubularComponent>
  <!-- Sequence 7: 8-1/4in MWD, positive pulse, directional + gamma ray -->
  <TubularComponent uid="tc-mwd">
    <TypeTubularComponent>MWD pulser</TypeTubularComponent>
    <Sequence>7</Sequence>
    <Description>8-1/4in MWD, positive pulse, directional + gamma ray</Description>
    <Id uom="in">3.5</Id>
    <Od uom="in">8.25</Od>
    <Len uom="ft">30.0</Len>
    <WtPerLen uom="lbm/ft">149.0</WtPerLen>
    <TypeMaterial>non-magnetic steel</TypeMaterial>
    <Vendor>Generic MWD</Vendor>
    <Model>PP825</Model>
    <MwdTool>
      <FlowrateMn uom="gal[US]/min">400</FlowrateMn>
      <FlowrateMx uom="gal[US]/min">1200</FlowrateMx>
      <TempMx uom="degF">302</TempMx>
      <Sensor uid="tc-mwd-s1">
        <TypeMeasurement>gamma ray</TypeMeasurement>
        <OffsetBot uom="ft">11.0</OffsetBot>
      </Sensor>
      <Sensor uid="tc-mwd-s2">
        <TypeMeasurement>azimuth</TypeMeasurement>
        <OffsetBot uom="ft">20.5</OffsetBot>
      </Sensor>
    </MwdTool>
  </TubularComponent>
  <!-- Sequence 8: String stabilizer 12-1/8in, integral spiral blades -->
  <TubularComponent uid="tc-ss2">
    <TypeTubularComponent>stabilizer string</TypeTubularComponent>
    <Sequence>8</Sequence>
    <Description>String stabilizer 12-1/8in, integral spiral blades</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">8.0</Od>
    <OdMx uom="in">12.125</OdMx>
    <Len uom="ft">6.0</Len>
    <WtPerLen uom="lbm/ft">160.0</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
    <Stabilizer uid="st-ss2">
      <LenBlade uom="ft">2.0</LenBlade>
      <LenBladeGauge uom="ft">1.5</LenBladeGauge>
      <OdBladeMx uom="in">12.125</OdBladeMx>
      <OdBladeMn uom="in">12.0</OdBladeMn>
      <DistBladeBot uom="ft">2.0</DistBladeBot>
      <ShapeBlade>spiral</ShapeBlade>
      <TypeBlade>integral</TypeBlade>
    </Stabilizer>
  </TubularComponent>
  <!-- Sequence 9: 3 x drill collar 8in x 2-13/16in, 6-5/8 REG, spiral -->
  <TubularComponent uid="tc-dc2">
    <TypeTubularComponent>drill collar</TypeTubularComponent>
    <Sequence>9</Sequence>
    <Description>3 x drill collar 8in x 2-13/16in, 6-5/8 REG, spiral</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">8.0</Od>
    <Len uom="ft">90.0</Len>
    <LenJointAv uom="ft">30.0</LenJointAv>
    <NumJointStand>3</NumJointStand>
    <WtPerLen uom="lbm/ft">149.8</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
  </TubularComponent>
  <!-- Sequence 10: String stabilizer 12-1/8in, integral spiral blades -->
  <TubularComponent uid="tc-ss3">
    <TypeTubularComponent>stabilizer string</TypeTubularComponent>
    <Sequence>10</Sequence>
    <Description>String stabilizer 12-1/8in, integral spiral blades</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">8.0</Od>
    <OdMx uom="in">12.125</OdMx>
    <Len uom="ft">6.0</Len>
    <WtPerLen uom="lbm/ft">160.0</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
    <Stabilizer uid="st-ss3">
      <LenBlade uom="ft">2.0</LenBlade>
      <LenBladeGauge uom="ft">1.5</LenBladeGauge>
      <OdBladeMx uom="in">12.125</OdBladeMx>
      <OdBladeMn uom="in">12.0</OdBladeMn>
      <DistBladeBot uom="ft">2.0</DistBladeBot>
      <ShapeBlade>spiral</ShapeBlade>
      <TypeBlade>integral</TypeBlade>
    </Stabilizer>
  </TubularComponent>
  <!-- Sequence 11: 6 x drill collar 8in x 2-13/16in, 6-5/8 REG, spiral -->
  <TubularComponent uid="tc-dc3">
    <TypeTubularComponent>drill collar</TypeTubularComponent>
    <Sequence>11</Sequence>
    <Description>6 x drill collar 8in x 2-13/16in, 6-5/8 REG, spiral</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">8.0</Od>
    <Len uom="ft">180.0</Len>
    <LenJointAv uom="ft">30.0</LenJointAv>
    <NumJointStand>3</NumJointStand>
    <WtPerLen uom="lbm/ft">149.8</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
  </TubularComponent>
  <!-- Sequence 12: 8in hydraulic drilling jar, double acting -->
  <TubularComponent uid="tc-jar">
    <TypeTubularComponent>jar</TypeTubularComponent>
    <Sequence>12</Sequence>
    <Description>8in hydraulic drilling jar, double acting</Description>
    <Id uom="in">3.0</Id>
    <Od uom="in">8.0</Od>
    <Len uom="ft">32.0</Len>
    <WtPerLen uom="lbm/ft">146.9</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
    <Vendor>Generic Jars</Vendor>
    <Model>HDJ-800</Model>
    <Jar>
      <ForUpTrip uom="klbf">150</ForUpTrip>
      <ForDownTrip uom="klbf">70</ForDownTrip>
      <TypeJar>hydraulic</TypeJar>
      <JarAction>both</JarAction>
    </Jar>
  </TubularComponent>
  <!-- Sequence 13: Crossover sub 6-5/8 REG pin x NC50 box -->
  <TubularComponent uid="tc-xo">
    <TypeTubularComponent>sub-crossover</TypeTubularComponent>
    <Sequence>13</Sequence>
    <Description>Crossover sub 6-5/8 REG pin x NC50 box</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">8.0</Od>
    <Len uom="ft">3.0</Len>
    <WtPerLen uom="lbm/ft">149.8</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
    <Connection uid="tc-xo-c1">
      <Od uom="in">8.0</Od>
      <TypeThread>6-5/8 REG</TypeThread>
      <Position>bottom</Position>
    </Connection>
    <Connection uid="tc-xo-c2">
      <Od uom="in">6.5</Od>
      <TypeThread>NC50</TypeThread>
      <Position>top</Position>
    </Connection>
  </TubularComponent>
  <!-- Sequence 14: 15 jts 5in HWDP, 3in ID, NC50 6-1/2in tool joints -->
  <TubularComponent uid="tc-hwdp">
    <TypeTubularComponent>heavy weight drill pipe</TypeTubularComponent>
    <Sequence>14</Sequence>
    <Description>15 jts 5in HWDP, 3in ID, NC50 6-1/2in tool joints</Description>
    <Id uom="in">3.0</Id>
    <Od uom="in">5.0</Od>
    <OdMx uom="in">6.5</OdMx>
    <Len uom="ft">450.0</Len>
    <LenJointAv uom="ft">30.0</LenJointAv>
    <NumJointStand>3</NumJointStand>
    <WtPerLen uom="lbm/ft">49.3</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
  </TubularComponent>
  <!-- Sequence 15: 5in 19.50 ppf S-135 drill pipe, NC50 6-5/8in tool joints, premium class -->
  <TubularComponent uid="tc-dp">
    <TypeTubularComponent>drill pipe</TypeTubularComponent>
    <Sequence>15</Sequence>
    <Description>5in 19.50 ppf S-135 drill pipe, NC50 6-5/8in tool joints, premium class</Description>
    <Id uom="in">4.276</Id>
    <Od uom="in">5.0</Od>
    <OdMx uom="in">6.625</OdMx>
    <Len uom="ft">8000.0</Len>
    <LenJointAv uom="ft">31.0</LenJointAv>
    <NumJointStand>3</NumJointStand>
    <WtPerLen uom="lbm/ft">19.5</WtPerLen>
    <Grade>S-135</Grade>
    <TensYield uom="psi">135000</TensYield>
    <ClassService>premium</ClassService>
    <TypeMaterial>steel</TypeMaterial>
  </TubularComponent>
  <Wellbore>
    <eml:ContentType>application/x-witsml+xml;version=2.0;type=Wellbore</eml:ContentType>
    <eml:Title>EX-12 ST0</eml:Title>
    <eml:Uuid>0d3f7a21-4c6b-4e59-8a2d-7f1b9c3e5a80</eml:Uuid>
  </Wellbore>
</Tubular>
