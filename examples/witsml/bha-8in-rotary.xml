<?xml version="1.0" encoding="UTF-8"?>
<!--
  8-1/2in rotary BHA, planning export (WITSML 2.0 Tubular).
  Components are written TOP FIRST (drill pipe first, bit last), as this planning
  system exports them; Sequence follows the WITSML definition: 1 = bit (first
  component into the hole), numbering upward.
  Lengths in ft, diameters in in, linear weights in lbm/ft.
-->
<Tubular xmlns="http://www.energistics.org/energyml/data/witsmlv2"
         xmlns:eml="http://www.energistics.org/energyml/data/commonv2"
         uuid="6b1e3c52-9f0a-4d8e-b7a1-2c5f8e4d9a13" schemaVersion="2.0" existenceKind="planned">
  <eml:Citation>
    <eml:Title>BHA #3 - 8-1/2in rotary, intermediate section</eml:Title>
    <eml:Originator>Drilling Engineering</eml:Originator>
    <eml:Creation>2024-05-14T09:30:00Z</eml:Creation>
    <eml:Format>Example Operator:BHA Planner 4.2/xml</eml:Format>
    <eml:Description>Packed rotary assembly: PDC bit, near-bit and two string stabilizers (8-3/8in), MWD, NMDC, 6-1/2in collars, jar, 5in HWDP and 5in S-135 drill pipe.</eml:Description>
  </eml:Citation>
  <TypeTubularAssy>drilling</TypeTubularAssy>
  <ValveFloat>true</ValveFloat>
  <SourceNuclear>false</SourceNuclear>
  <DiaHoleAssy uom="in">8.5</DiaHoleAssy>
  <!-- Sequence 12: 5in 19.50 ppf S-135 drill pipe, NC50 6-5/8in tool joints, premium class -->
  <TubularComponent uid="tc-dp">
    <TypeTubularComponent>drill pipe</TypeTubularComponent>
    <Sequence>12</Sequence>
    <Description>5in 19.50 ppf S-135 drill pipe, NC50 6-5/8in tool joints, premium class</Description>
    <Id uom="in">4.276</Id>
    <Od uom="in">5.0</Od>
    <OdMx uom="in">6.625</OdMx>
    <Len uom="ft">9000.0</Len>
    <LenJointAv uom="ft">31.0</LenJointAv>
    <NumJointStand>3</NumJointStand>
    <WtPerLen uom="lbm/ft">19.5</WtPerLen>
    <Grade>S-135</Grade>
    <TensYield uom="psi">135000</TensYield>
    <ClassService>premium</ClassService>
    <TypeMaterial>steel</TypeMaterial>
  </TubularComponent>
  <!-- Sequence 11: 10 jts 5in HWDP, 3in ID, NC50 6-1/2in tool joints -->
  <TubularComponent uid="tc-hwdp">
    <TypeTubularComponent>heavy weight drill pipe</TypeTubularComponent>
    <Sequence>11</Sequence>
    <Description>10 jts 5in HWDP, 3in ID, NC50 6-1/2in tool joints</Description>
    <Id uom="in">3.0</Id>
    <Od uom="in">5.0</Od>
    <OdMx uom="in">6.5</OdMx>
    <Len uom="ft">300.0</Len>
    <LenJointAv uom="ft">30.0</LenJointAv>
    <NumJointStand>3</NumJointStand>
    <WtPerLen uom="lbm/ft">49.3</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
  </TubularComponent>
  <!-- Sequence 10: Crossover sub NC46 pin x NC50 box -->
  <TubularComponent uid="tc-xo">
    <TypeTubularComponent>sub-crossover</TypeTubularComponent>
    <Sequence>10</Sequence>
    <Description>Crossover sub NC46 pin x NC50 box</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">6.5</Od>
    <Len uom="ft">3.0</Len>
    <WtPerLen uom="lbm/ft">91.8</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
    <Connection uid="tc-xo-c1">
      <Od uom="in">6.5</Od>
      <TypeThread>NC46</TypeThread>
      <Position>bottom</Position>
    </Connection>
    <Connection uid="tc-xo-c2">
      <Od uom="in">6.5</Od>
      <TypeThread>NC50</TypeThread>
      <Position>top</Position>
    </Connection>
  </TubularComponent>
  <!-- Sequence 9: 6-1/2in hydraulic drilling jar, double acting -->
  <TubularComponent uid="tc-jar">
    <TypeTubularComponent>jar</TypeTubularComponent>
    <Sequence>9</Sequence>
    <Description>6-1/2in hydraulic drilling jar, double acting</Description>
    <Id uom="in">2.75</Id>
    <Od uom="in">6.5</Od>
    <Len uom="ft">32.0</Len>
    <WtPerLen uom="lbm/ft">92.6</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
    <Vendor>Generic Jars</Vendor>
    <Model>HDJ-650</Model>
    <Jar>
      <ForUpTrip uom="klbf">95</ForUpTrip>
      <ForDownTrip uom="klbf">45</ForDownTrip>
      <TypeJar>hydraulic</TypeJar>
      <JarAction>both</JarAction>
    </Jar>
  </TubularComponent>
  <!-- Sequence 8: 2 x drill collar 6-1/2in x 2-13/16in, NC46, slick -->
  <TubularComponent uid="tc-dc2">
    <TypeTubularComponent>drill collar</TypeTubularComponent>
    <Sequence>8</Sequence>
    <Description>2 x drill collar 6-1/2in x 2-13/16in, NC46, slick</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">6.5</Od>
    <Len uom="ft">60.0</Len>
    <LenJointAv uom="ft">30.0</LenJointAv>
    <WtPerLen uom="lbm/ft">91.8</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
  </TubularComponent>
  <!-- Sequence 7: String stabilizer 8-3/8in, integral spiral blades -->
  <TubularComponent uid="tc-ss2">
    <TypeTubularComponent>stabilizer string</TypeTubularComponent>
    <Sequence>7</Sequence>
    <Description>String stabilizer 8-3/8in, integral spiral blades</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">6.5</Od>
    <OdMx uom="in">8.375</OdMx>
    <Len uom="ft">5.0</Len>
    <WtPerLen uom="lbm/ft">98.0</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
    <Stabilizer uid="st-ss2">
      <LenBlade uom="ft">1.5</LenBlade>
      <LenBladeGauge uom="ft">1.0</LenBladeGauge>
      <OdBladeMx uom="in">8.375</OdBladeMx>
      <OdBladeMn uom="in">8.25</OdBladeMn>
      <DistBladeBot uom="ft">1.75</DistBladeBot>
      <ShapeBlade>spiral</ShapeBlade>
      <TypeBlade>integral</TypeBlade>
    </Stabilizer>
  </TubularComponent>
  <!-- Sequence 6: 3 x drill collar 6-1/2in x 2-13/16in, NC46, slick -->
  <TubularComponent uid="tc-dc1">
    <TypeTubularComponent>drill collar</TypeTubularComponent>
    <Sequence>6</Sequence>
    <Description>3 x drill collar 6-1/2in x 2-13/16in, NC46, slick</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">6.5</Od>
    <Len uom="ft">90.0</Len>
    <LenJointAv uom="ft">30.0</LenJointAv>
    <NumJointStand>3</NumJointStand>
    <WtPerLen uom="lbm/ft">91.8</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
  </TubularComponent>
  <!-- Sequence 5: String stabilizer 8-3/8in, integral spiral blades -->
  <TubularComponent uid="tc-ss1">
    <TypeTubularComponent>stabilizer string</TypeTubularComponent>
    <Sequence>5</Sequence>
    <Description>String stabilizer 8-3/8in, integral spiral blades</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">6.5</Od>
    <OdMx uom="in">8.375</OdMx>
    <Len uom="ft">5.0</Len>
    <WtPerLen uom="lbm/ft">98.0</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
    <Stabilizer uid="st-ss1">
      <LenBlade uom="ft">1.5</LenBlade>
      <LenBladeGauge uom="ft">1.0</LenBladeGauge>
      <OdBladeMx uom="in">8.375</OdBladeMx>
      <OdBladeMn uom="in">8.25</OdBladeMn>
      <DistBladeBot uom="ft">1.75</DistBladeBot>
      <ShapeBlade>spiral</ShapeBlade>
      <TypeBlade>integral</TypeBlade>
    </Stabilizer>
  </TubularComponent>
  <!-- Sequence 4: Non-magnetic drill collar 6-1/2in x 2-13/16in, NC46 -->
  <TubularComponent uid="tc-nmdc">
    <TypeTubularComponent>non-magnetic collar</TypeTubularComponent>
    <Sequence>4</Sequence>
    <Description>Non-magnetic drill collar 6-1/2in x 2-13/16in, NC46</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">6.5</Od>
    <Len uom="ft">30.0</Len>
    <LenJointAv uom="ft">30.0</LenJointAv>
    <WtPerLen uom="lbm/ft">91.8</WtPerLen>
    <TypeMaterial>non-magnetic steel</TypeMaterial>
  </TubularComponent>
  <!-- Sequence 3: 6-3/4in MWD, positive pulse, directional + gamma ray -->
  <TubularComponent uid="tc-mwd">
    <TypeTubularComponent>MWD pulser</TypeTubularComponent>
    <Sequence>3</Sequence>
    <Description>6-3/4in MWD, positive pulse, directional + gamma ray</Description>
    <Id uom="in">3.25</Id>
    <Od uom="in">6.75</Od>
    <Len uom="ft">30.0</Len>
    <WtPerLen uom="lbm/ft">93.5</WtPerLen>
    <TypeMaterial>non-magnetic steel</TypeMaterial>
    <Vendor>Generic MWD</Vendor>
    <Model>PP675</Model>
    <MwdTool>
      <FlowrateMn uom="gal[US]/min">250</FlowrateMn>
      <FlowrateMx uom="gal[US]/min">650</FlowrateMx>
      <TempMx uom="degF">302</TempMx>
      <Sensor uid="tc-mwd-s1">
        <TypeMeasurement>gamma ray</TypeMeasurement>
        <OffsetBot uom="ft">11.5</OffsetBot>
      </Sensor>
      <Sensor uid="tc-mwd-s2">
        <TypeMeasurement>azimuth</TypeMeasurement>
        <OffsetBot uom="ft">21.0</OffsetBot>
      </Sensor>
    </MwdTool>
  </TubularComponent>
  <!-- Sequence 2: Near-bit stabilizer 8-3/8in, integral spiral blades, box x box -->
  <TubularComponent uid="tc-nbs">
    <TypeTubularComponent>stabilizer near bit</TypeTubularComponent>
    <Sequence>2</Sequence>
    <Description>Near-bit stabilizer 8-3/8in, integral spiral blades, box x box</Description>
    <Id uom="in">2.8125</Id>
    <Od uom="in">6.5</Od>
    <OdMx uom="in">8.375</OdMx>
    <Len uom="ft">5.0</Len>
    <WtPerLen uom="lbm/ft">98.0</WtPerLen>
    <TypeMaterial>steel</TypeMaterial>
    <Stabilizer uid="st-nbs">
      <LenBlade uom="ft">1.5</LenBlade>
      <LenBladeGauge uom="ft">1.0</LenBladeGauge>
      <OdBladeMx uom="in">8.375</OdBladeMx>
      <OdBladeMn uom="in">8.25</OdBladeMn>
      <DistBladeBot uom="ft">1.25</DistBladeBot>
      <ShapeBlade>spiral</ShapeBlade>
      <TypeBlade>integral</TypeBlade>
    </Stabilizer>
  </TubularComponent>
  <!-- Sequence 1: 8-1/2in PDC bit, 6 blades, 16 mm cutters, 4-1/2 REG pin -->
  <TubularComponent uid="tc-bit">
    <TypeTubularComponent>bit PDC fixed cutter</TypeTubularComponent>
    <Sequence>1</Sequence>
    <Description>8-1/2in PDC bit, 6 blades, 16 mm cutters, 4-1/2 REG pin</Description>
    <Id uom="in">2.25</Id>
    <Od uom="in">8.5</Od>
    <Len uom="ft">1.0</Len>
    <TypeMaterial>steel</TypeMaterial>
    <Vendor>Generic Bits</Vendor>
    <Model>PDC616</Model>
    <AreaNozzleFlow uom="in2">0.663</AreaNozzleFlow>
    <Connection uid="tc-bit-c1">
      <Od uom="in">6.5</Od>
      <TypeThread>4-1/2 REG</TypeThread>
      <Position>top</Position>
    </Connection>
    <BitRecord uid="br-1">
      <NumBit>3</NumBit>
      <DiaBit uom="in">8.5</DiaBit>
      <Manufacturer>Generic Bits</Manufacturer>
      <TypeBit>PDC</TypeBit>
      <CodeIADC>M323</CodeIADC>
    </BitRecord>
    <Nozzle uid="tc-bit-nz1">
      <Index>1</Index>
      <DiaNozzle uom="in">0.375</DiaNozzle>
      <TypeNozzle>normal</TypeNozzle>
    </Nozzle>
    <Nozzle uid="tc-bit-nz2">
      <Index>2</Index>
      <DiaNozzle uom="in">0.375</DiaNozzle>
      <TypeNozzle>normal</TypeNozzle>
    </Nozzle>
    <Nozzle uid="tc-bit-nz3">
      <Index>3</Index>
      <DiaNozzle uom="in">0.375</DiaNozzle>
      <TypeNozzle>normal</TypeNozzle>
    </Nozzle>
    <Nozzle uid="tc-bit-nz4">
      <Index>4</Index>
      <DiaNozzle uom="in">0.375</DiaNozzle>
      <TypeNozzle>normal</TypeNozzle>
    </Nozzle>
    <Nozzle uid="tc-bit-nz5">
      <Index>5</Index>
      <DiaNozzle uom="in">0.375</DiaNozzle>
      <TypeNozzle>normal</TypeNozzle>
    </Nozzle>
    <Nozzle uid="tc-bit-nz6">
      <Index>6</Index>
      <DiaNozzle uom="in">0.375</DiaNozzle>
      <TypeNozzle>normal</TypeNozzle>
    </Nozzle>
  </TubularComponent>
  <Wellbore>
    <eml:ContentType>application/x-witsml+xml;version=2.0;type=Wellbore</eml:ContentType>
    <eml:Title>EX-12 ST0</eml:Title>
    <eml:Uuid>0d3f7a21-4c6b-4e59-8a2d-7f1b9c3e5a80</eml:Uuid>
  </Wellbore>
</Tubular>
