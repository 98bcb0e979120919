<?xml version="1.0" encoding="UTF-8"?>
<!--
  Same 8-1/2in rotary BHA as bha-8in-rotary.xml, in WITSML 1.4.1.1 (tubular object).
  Components are written TOP FIRST (drill pipe first, bit last); sequence 1 = bit
  (first component into the hole), numbering upward.
  Element order follows the 1.4.1.1 obj_tubular / cs_tubularComponent sequence.
  Note: the 1.4.1.1 element for the component type is typeTubularComp
  (typeTubularComponent is the 2.0 name).
-->
<tubulars xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <tubular uidWell="W-EX12" uidWellbore="WB-EX12-ST0" uid="TUB-BHA3-8.5">
    <nameWell>EX-12</nameWell>
    <nameWellbore>EX-12 ST0</nameWellbore>
    <name>BHA #3 - 8-1/2in rotary, intermediate section</name>
    <typeTubularAssy>drilling</typeTubularAssy>
    <valveFloat>true</valveFloat>
    <sourceNuclear>false</sourceNuclear>
    <diaHoleAssy uom="in">8.5</diaHoleAssy>
    <!-- sequence 12: 5in 19.50 ppf S-135 drill pipe, NC50 6-5/8in tool joints, premium class -->
    <tubularComponent uid="tc-dp">
      <typeTubularComp>drill pipe</typeTubularComp>
      <sequence>12</sequence>
      <description>5in 19.50 ppf S-135 drill pipe, NC50 6-5/8in tool joints, premium class</description>
      <id uom="in">4.276</id>
      <od uom="in">5.0</od>
      <odMx uom="in">6.625</odMx>
      <len uom="ft">9000.0</len>
      <lenJointAv uom="ft">31.0</lenJointAv>
      <numJointStand>3</numJointStand>
      <wtPerLen uom="lbm/ft">19.5</wtPerLen>
      <grade>S-135</grade>
      <tensYield uom="psi">135000</tensYield>
      <classService>premium</classService>
      <typeMaterial>steel</typeMaterial>
    </tubularComponent>
    <!-- sequence 11: 10 jts 5in HWDP, 3in ID, NC50 6-1/2in tool joints -->
    <tubularComponent uid="tc-hwdp">
      <typeTubularComp>heavy weight drill pipe</typeTubularComp>
      <sequence>11</sequence>
      <description>10 jts 5in HWDP, 3in ID, NC50 6-1/2in tool joints</description>
      <id uom="in">3.0</id>
      <od uom="in">5.0</od>
      <odMx uom="in">6.5</odMx>
      <len uom="ft">300.0</len>
      <lenJointAv uom="ft">30.0</lenJointAv>
      <numJointStand>3</numJointStand>
      <wtPerLen uom="lbm/ft">49.3</wtPerLen>
      <typeMaterial>steel</typeMaterial>
    </tubularComponent>
    <!-- sequence 10: Crossover sub NC46 pin x NC50 box -->
    <tubularComponent uid="tc-xo">
      <typeTubularComp>sub-crossover</typeTubularComp>
      <sequence>10</sequence>
      <description>Crossover sub NC46 pin x NC50 box</description>
      <id uom="in">2.8125</id>
      <od uom="in">6.5</od>
      <len uom="ft">3.0</len>
      <wtPerLen uom="lbm/ft">91.8</wtPerLen>
      <typeMaterial>steel</typeMaterial>
      <connection uid="tc-xo-c1">
        <od uom="in">6.5</od>
        <typeThread>NC46</typeThread>
        <position>bottom</position>
      </connection>
      <connection uid="tc-xo-c2">
        <od uom="in">6.5</od>
        <typeThread>NC50</typeThread>
        <position>top</position>
      </connection>
    </tubularComponent>
    <!-- sequence 9: 6-1/2in hydraulic drilling jar, double acting -->
    <tubularComponent uid="tc-jar">
      <typeTubularComp>jar</typeTubularComp>
      <sequence>9</sequence>
      <description>6-1/2in hydraulic drilling jar, double acting</description>
      <id uom="in">2.75</id>
      <od uom="in">6.5</od>
      <len uom="ft">32.0</len>
      <wtPerLen uom="lbm/ft">92.6</wtPerLen>
      <typeMaterial>steel</typeMaterial>
      <vendor>Generic Jars</vendor>
      <model>HDJ-650</model>
      <jar>
        <forUpTrip uom="klbf">95</forUpTrip>
        <forDownTrip uom="klbf">45</forDownTrip>
        <typeJar>hydraulic</typeJar>
        <jarAction>both</jarAction>
      </jar>
    </tubularComponent>
    <!-- sequence 8: 2 x drill collar 6-1/2in x 2-13/16in, NC46, slick -->
    <tubularComponent uid="tc-dc2">
      <typeTubularComp>drill collar</typeTubularComp>
      <sequence>8</sequence>
      <description>2 x drill collar 6-1/2in x 2-13/16in, NC46, slick</description>
      <id uom="in">2.8125</id>
      <od uom="in">6.5</od>
      <len uom="ft">60.0</len>
      <lenJointAv uom="ft">30.0</lenJointAv>
      <wtPerLen uom="lbm/ft">91.8</wtPerLen>
      <typeMaterial>steel</typeMaterial>
    </tubularComponent>
    <!-- sequence 7: String stabilizer 8-3/8in, integral spiral blades -->
    <tubularComponent uid="tc-ss2">
      <typeTubularComp>stabilizer string</typeTubularComp>
      <sequence>7</sequence>
      <description>String stabilizer 8-3/8in, integral spiral blades</description>
      <id uom="in">2.8125</id>
      <od uom="in">6.5</od>
      <odMx uom="in">8.375</odMx>
      <len uom="ft">5.0</len>
      <wtPerLen uom="lbm/ft">98.0</wtPerLen>
      <typeMaterial>steel</typeMaterial>
      <stabilizer uid="st-ss2">
        <lenBlade uom="ft">1.5</lenBlade>
        <lenBladeGauge uom="ft">1.0</lenBladeGauge>
        <odBladeMx uom="in">8.375</odBladeMx>
        <odBladeMn uom="in">8.25</odBladeMn>
        <distBladeBot uom="ft">1.75</distBladeBot>
        <shapeBlade>spiral</shapeBlade>
        <typeBlade>integral</typeBlade>
      </stabilizer>
    </tubularComponent>
    <!-- sequence 6: 3 x drill collar 6-1/2in x 2-13/16in, NC46, slick -->
    <tubularComponent uid="tc-dc1">
      <typeTubularComp>drill collar</typeTubularComp>
      <sequence>6</sequence>
      <description>3 x drill collar 6-1/2in x 2-13/16in, NC46, slick</description>
      <id uom="in">2.8125</id>
      <od uom="in">6.5</od>
      <len uom="ft">90.0</len>
      <lenJointAv uom="ft">30.0</lenJointAv>
      <numJointStand>3</numJointStand>
      <wtPerLen uom="lbm/ft">91.8</wtPerLen>
      <typeMaterial>steel</typeMaterial>
    </tubularComponent>
    <!-- sequence 5: String stabilizer 8-3/8in, integral spiral blades -->
    <tubularComponent uid="tc-ss1">
      <typeTubularComp>stabilizer string</typeTubularComp>
      <sequence>5</sequence>
      <description>String stabilizer 8-3/8in, integral spiral blades</description>
      <id uom="in">2.8125</id>
      <od uom="in">6.5</od>
      <odMx uom="in">8.375</odMx>
      <len uom="ft">5.0</len>
      <wtPerLen uom="lbm/ft">98.0</wtPerLen>
      <typeMaterial>steel</typeMaterial>
      <stabilizer uid="st-ss1">
        <lenBlade uom="ft">1.5</lenBlade>
        <lenBladeGauge uom="ft">1.0</lenBladeGauge>
        <odBladeMx uom="in">8.375</odBladeMx>
        <odBladeMn uom="in">8.25</odBladeMn>
        <distBladeBot uom="ft">1.75</distBladeBot>
        <shapeBlade>spiral</shapeBlade>
        <typeBlade>integral</typeBlade>
      </stabilizer>
    </tubularComponent>
    <!-- sequence 4: Non-magnetic drill collar 6-1/2in x 2-13/16in, NC46 -->
    <tubularComponent uid="tc-nmdc">
      <typeTubularComp>non-magnetic collar</typeTubularComp>
      <sequence>4</sequence>
      <description>Non-magnetic drill collar 6-1/2in x 2-13/16in, NC46</description>
      <id uom="in">2.8125</id>
      <od uom="in">6.5</od>
      <len uom="ft">30.0</len>
      <lenJointAv uom="ft">30.0</lenJointAv>
      <wtPerLen uom="lbm/ft">91.8</wtPerLen>
      <typeMaterial>non-magnetic steel</typeMaterial>
    </tubularComponent>
    <!-- sequence 3: 6-3/4in MWD, positive pulse, directional + gamma ray -->
    <tubularComponent uid="tc-mwd">
      <typeTubularComp>MWD pulser</typeTubularComp>
      <sequence>3</sequence>
      <description>6-3/4in MWD, positive pulse, directional + gamma ray</description>
      <id uom="in">3.25</id>
      <od uom="in">6.75</od>
      <len uom="ft">30.0</len>
      <wtPerLen uom="lbm/ft">93.5</wtPerLen>
      <typeMaterial>non-magnetic steel</typeMaterial>
      <vendor>Generic MWD</vendor>
      <model>PP675</model>
      <mwdTool>
        <flowrateMn uom="galUS/min">250</flowrateMn>
        <flowrateMx uom="galUS/min">650</flowrateMx>
        <tempMx uom="degF">302</tempMx>
        <sensor uid="tc-mwd-s1">
          <typeMeasurement>gamma ray</typeMeasurement>
          <offsetBot uom="ft">11.5</offsetBot>
        </sensor>
        <sensor uid="tc-mwd-s2">
          <typeMeasurement>azimuth</typeMeasurement>
          <offsetBot uom="ft">21.0</offsetBot>
        </sensor>
      </mwdTool>
    </tubularComponent>
    <!-- sequence 2: Near-bit stabilizer 8-3/8in, integral spiral blades, box x box -->
    <tubularComponent uid="tc-nbs">
      <typeTubularComp>stabilizer near bit</typeTubularComp>
      <sequence>2</sequence>
      <description>Near-bit stabilizer 8-3/8in, integral spiral blades, box x box</description>
      <id uom="in">2.8125</id>
      <od uom="in">6.5</od>
      <odMx uom="in">8.375</odMx>
      <len uom="ft">5.0</len>
      <wtPerLen uom="lbm/ft">98.0</wtPerLen>
      <typeMaterial>steel</typeMaterial>
      <stabilizer uid="st-nbs">
        <lenBlade uom="ft">1.5</lenBlade>
        <lenBladeGauge uom="ft">1.0</lenBladeGauge>
        <odBladeMx uom="in">8.375</odBladeMx>
        <odBladeMn uom="in">8.25</odBladeMn>
        <distBladeBot uom="ft">1.25</distBladeBot>
        <shapeBlade>spiral</shapeBlade>
        <typeBlade>integral</typeBlade>
      </stabilizer>
    </tubularComponent>
    <!-- sequence 1: 8-1/2in PDC bit, 6 blades, 16 mm cutters, 4-1/2 REG pin -->
    <tubularComponent uid="tc-bit">
      <typeTubularComp>bit PDC fixed cutter</typeTubularComp>
      <sequence>1</sequence>
      <description>8-1/2in PDC bit, 6 blades, 16 mm cutters, 4-1/2 REG pin</description>
      <id uom="in">2.25</id>
      <od uom="in">8.5</od>
      <len uom="ft">1.0</len>
      <typeMaterial>steel</typeMaterial>
      <vendor>Generic Bits</vendor>
      <model>PDC616</model>
      <bitRecord uid="br-1">
        <numBit>3</numBit>
        <diaBit uom="in">8.5</diaBit>
        <manufacturer>Generic Bits</manufacturer>
        <typeBit>PDC</typeBit>
        <codeIADC>M323</codeIADC>
      </bitRecord>
      <areaNozzleFlow uom="in2">0.663</areaNozzleFlow>
      <nozzle uid="tc-bit-nz1">
        <index>1</index>
        <diaNozzle uom="in">0.375</diaNozzle>
        <typeNozzle>normal</typeNozzle>
      </nozzle>
      <nozzle uid="tc-bit-nz2">
        <index>2</index>
        <diaNozzle uom="in">0.375</diaNozzle>
        <typeNozzle>normal</typeNozzle>
      </nozzle>
      <nozzle uid="tc-bit-nz3">
        <index>3</index>
        <diaNozzle uom="in">0.375</diaNozzle>
        <typeNozzle>normal</typeNozzle>
      </nozzle>
      <nozzle uid="tc-bit-nz4">
        <index>4</index>
        <diaNozzle uom="in">0.375</diaNozzle>
        <typeNozzle>normal</typeNozzle>
      </nozzle>
      <nozzle uid="tc-bit-nz5">
        <index>5</index>
        <diaNozzle uom="in">0.375</diaNozzle>
        <typeNozzle>normal</typeNozzle>
      </nozzle>
      <nozzle uid="tc-bit-nz6">
        <index>6</index>
        <diaNozzle uom="in">0.375</diaNozzle>
        <typeNozzle>normal</typeNozzle>
      </nozzle>
      <connection uid="tc-bit-c1">
        <od uom="in">6.5</od>
        <typeThread>4-1/2 REG</typeThread>
        <position>top</position>
      </connection>
    </tubularComponent>
    <commonData>
      <sourceName>Example Operator BHA Planner 4.2</sourceName>
      <dTimCreation>2024-05-14T09:30:00Z</dTimCreation>
      <dTimLastChange>2024-05-14T09:30:00Z</dTimLastChange>
      <itemState>plan</itemState>
      <comments>Packed rotary assembly: PDC bit, near-bit and two string stabilizers (8-3/8in), MWD, NMDC, 6-1/2in collars, jar, 5in HWDP and 5in S-135 drill pipe.</comments>
    </commonData>
  </tubular>
</tubulars>
