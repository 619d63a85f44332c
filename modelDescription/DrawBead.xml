<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wearsim draw bead simulator" guid="{d3923a78-1edc-4ecb-bdae-1a6fd6c25c7a}" description="Report 3.3: a strip bent by three fixed rigid rollers and drawn through them, with mu(alpha) friction and Archard wear on the rollers" generationTool="wearsim 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="DrawBead" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/Pa">
      <BaseUnit kg="-1" m="1" s="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-06"/>
    </Unit>
    <Unit name="Pa/m">
      <BaseUnit kg="1" m="-2" s="-2"/>
    </Unit>
    <Unit name="deg">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0.0" stopTime="1.1" stepSize="0.005"/>
  <ModelVariables>
    <ScalarVariable name="tool_displacement" valueReference="0" description="draw of the strip&apos;s right end (+x), the stroke" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bead_displacement" valueReference="1" description="travel of the upper roller downward (the bead depth)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pulling_reaction" valueReference="2" description="drawing force F_D: the pull on the strip&apos;s right end" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="clamping_force" valueReference="3" description="clamping force F_C: the force of the strip on the upper roller, upward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mu_avg" valueReference="4" description="sum |t_T| A / sum t_N A over the roller nodes in contact" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[1]" valueReference="5" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[2]" valueReference="6" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[3]" valueReference="7" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[4]" valueReference="8" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[5]" valueReference="9" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[6]" valueReference="10" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[7]" valueReference="11" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[8]" valueReference="12" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[9]" valueReference="13" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[10]" valueReference="14" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[11]" valueReference="15" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[12]" valueReference="16" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[13]" valueReference="17" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[14]" valueReference="18" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[15]" valueReference="19" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[16]" valueReference="20" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[17]" valueReference="21" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[18]" valueReference="22" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[19]" valueReference="23" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[20]" valueReference="24" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[21]" valueReference="25" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[22]" valueReference="26" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[23]" valueReference="27" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[24]" valueReference="28" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[25]" valueReference="29" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[26]" valueReference="30" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[27]" valueReference="31" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[28]" valueReference="32" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[29]" valueReference="33" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[30]" valueReference="34" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[31]" valueReference="35" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[32]" valueReference="36" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[33]" valueReference="37" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[34]" valueReference="38" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[35]" valueReference="39" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[36]" valueReference="40" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[37]" valueReference="41" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[38]" valueReference="42" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[39]" valueReference="43" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[40]" valueReference="44" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[41]" valueReference="45" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[42]" valueReference="46" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[43]" valueReference="47" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[44]" valueReference="48" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[45]" valueReference="49" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[46]" valueReference="50" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[47]" valueReference="51" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[48]" valueReference="52" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[49]" valueReference="53" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[50]" valueReference="54" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[51]" valueReference="55" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[52]" valueReference="56" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[53]" valueReference="57" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[54]" valueReference="58" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[55]" valueReference="59" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[56]" valueReference="60" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[57]" valueReference="61" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[58]" valueReference="62" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[59]" valueReference="63" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[60]" valueReference="64" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[61]" valueReference="65" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[62]" valueReference="66" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[63]" valueReference="67" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[64]" valueReference="68" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[65]" valueReference="69" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[66]" valueReference="70" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[67]" valueReference="71" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[68]" valueReference="72" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[69]" valueReference="73" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[70]" valueReference="74" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[71]" valueReference="75" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[72]" valueReference="76" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[73]" valueReference="77" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[74]" valueReference="78" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[75]" valueReference="79" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[76]" valueReference="80" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[77]" valueReference="81" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[78]" valueReference="82" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[79]" valueReference="83" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[80]" valueReference="84" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[81]" valueReference="85" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[82]" valueReference="86" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[83]" valueReference="87" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[84]" valueReference="88" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[85]" valueReference="89" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[86]" valueReference="90" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[87]" valueReference="91" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[88]" valueReference="92" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[89]" valueReference="93" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[90]" valueReference="94" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[91]" valueReference="95" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[92]" valueReference="96" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[93]" valueReference="97" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[94]" valueReference="98" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[95]" valueReference="99" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[96]" valueReference="100" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[97]" valueReference="101" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[98]" valueReference="102" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[99]" valueReference="103" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[1]" valueReference="104" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[2]" valueReference="105" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[3]" valueReference="106" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[4]" valueReference="107" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[5]" valueReference="108" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[6]" valueReference="109" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[7]" valueReference="110" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[8]" valueReference="111" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[9]" valueReference="112" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[10]" valueReference="113" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[11]" valueReference="114" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[12]" valueReference="115" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[13]" valueReference="116" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[14]" valueReference="117" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[15]" valueReference="118" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[16]" valueReference="119" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[17]" valueReference="120" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[18]" valueReference="121" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[19]" valueReference="122" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[20]" valueReference="123" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[21]" valueReference="124" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[22]" valueReference="125" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[23]" valueReference="126" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[24]" valueReference="127" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[25]" valueReference="128" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[26]" valueReference="129" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[27]" valueReference="130" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[28]" valueReference="131" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[29]" valueReference="132" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[30]" valueReference="133" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[31]" valueReference="134" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[32]" valueReference="135" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[33]" valueReference="136" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[34]" valueReference="137" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[35]" valueReference="138" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[36]" valueReference="139" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[37]" valueReference="140" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[38]" valueReference="141" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[39]" valueReference="142" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[40]" valueReference="143" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[41]" valueReference="144" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[42]" valueReference="145" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[43]" valueReference="146" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[44]" valueReference="147" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[45]" valueReference="148" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[46]" valueReference="149" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[47]" valueReference="150" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[48]" valueReference="151" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[49]" valueReference="152" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[50]" valueReference="153" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[51]" valueReference="154" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[52]" valueReference="155" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[53]" valueReference="156" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[54]" valueReference="157" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[55]" valueReference="158" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[56]" valueReference="159" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[57]" valueReference="160" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[58]" valueReference="161" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[59]" valueReference="162" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[60]" valueReference="163" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[61]" valueReference="164" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[62]" valueReference="165" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[63]" valueReference="166" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[64]" valueReference="167" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[65]" valueReference="168" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[66]" valueReference="169" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[67]" valueReference="170" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[68]" valueReference="171" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[69]" valueReference="172" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[70]" valueReference="173" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[71]" valueReference="174" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[72]" valueReference="175" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[73]" valueReference="176" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[74]" valueReference="177" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[75]" valueReference="178" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[76]" valueReference="179" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[77]" valueReference="180" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[78]" valueReference="181" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[79]" valueReference="182" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[80]" valueReference="183" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[81]" valueReference="184" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[82]" valueReference="185" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[83]" valueReference="186" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[84]" valueReference="187" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[85]" valueReference="188" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[86]" valueReference="189" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[87]" valueReference="190" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[88]" valueReference="191" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[89]" valueReference="192" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[90]" valueReference="193" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[91]" valueReference="194" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[92]" valueReference="195" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[93]" valueReference="196" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[94]" valueReference="197" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[95]" valueReference="198" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[96]" valueReference="199" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[97]" valueReference="200" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[98]" valueReference="201" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[99]" valueReference="202" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[1]" valueReference="203" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[2]" valueReference="204" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="5.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[3]" valueReference="205" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="11.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[4]" valueReference="206" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="16.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[5]" valueReference="207" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="22.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[6]" valueReference="208" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="28.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[7]" valueReference="209" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="33.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[8]" valueReference="210" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="39.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[9]" valueReference="211" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="45.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[10]" valueReference="212" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="50.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[11]" valueReference="213" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="56.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[12]" valueReference="214" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="61.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[13]" valueReference="215" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="67.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[14]" valueReference="216" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="73.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[15]" valueReference="217" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="78.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[16]" valueReference="218" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="84.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[17]" valueReference="219" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[18]" valueReference="220" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="95.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[19]" valueReference="221" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="101.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[20]" valueReference="222" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="106.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[21]" valueReference="223" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="112.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[22]" valueReference="224" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="118.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[23]" valueReference="225" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="123.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[24]" valueReference="226" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="129.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[25]" valueReference="227" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="135.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[26]" valueReference="228" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="140.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[27]" valueReference="229" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="146.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[28]" valueReference="230" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="151.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[29]" valueReference="231" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="157.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[30]" valueReference="232" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="163.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[31]" valueReference="233" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="168.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[32]" valueReference="234" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="174.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[33]" valueReference="235" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="180.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[34]" valueReference="236" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="180.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[35]" valueReference="237" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="185.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[36]" valueReference="238" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="191.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[37]" valueReference="239" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="196.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[38]" valueReference="240" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="202.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[39]" valueReference="241" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="208.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[40]" valueReference="242" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="213.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[41]" valueReference="243" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="219.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[42]" valueReference="244" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="225.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[43]" valueReference="245" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="230.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[44]" valueReference="246" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="236.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[45]" valueReference="247" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="241.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[46]" valueReference="248" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="247.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[47]" valueReference="249" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="253.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[48]" valueReference="250" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="258.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[49]" valueReference="251" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="264.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[50]" valueReference="252" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="270.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[51]" valueReference="253" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="275.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[52]" valueReference="254" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="281.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[53]" valueReference="255" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="286.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[54]" valueReference="256" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="292.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[55]" valueReference="257" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="298.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[56]" valueReference="258" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="303.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[57]" valueReference="259" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="309.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[58]" valueReference="260" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="315.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[59]" valueReference="261" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="320.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[60]" valueReference="262" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="326.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[61]" valueReference="263" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="331.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[62]" valueReference="264" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="337.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[63]" valueReference="265" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="343.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[64]" valueReference="266" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="348.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[65]" valueReference="267" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="354.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[66]" valueReference="268" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="360.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[67]" valueReference="269" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[68]" valueReference="270" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="5.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[69]" valueReference="271" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="11.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[70]" valueReference="272" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="16.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[71]" valueReference="273" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="22.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[72]" valueReference="274" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="28.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[73]" valueReference="275" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="33.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[74]" valueReference="276" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="39.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[75]" valueReference="277" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="45.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[76]" valueReference="278" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="50.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[77]" valueReference="279" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="56.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[78]" valueReference="280" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="61.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[79]" valueReference="281" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="67.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[80]" valueReference="282" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="73.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[81]" valueReference="283" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="78.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[82]" valueReference="284" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="84.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[83]" valueReference="285" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[84]" valueReference="286" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="95.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[85]" valueReference="287" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="101.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[86]" valueReference="288" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="106.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[87]" valueReference="289" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="112.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[88]" valueReference="290" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="118.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[89]" valueReference="291" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="123.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[90]" valueReference="292" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="129.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[91]" valueReference="293" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="135.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[92]" valueReference="294" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="140.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[93]" valueReference="295" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="146.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[94]" valueReference="296" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="151.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[95]" valueReference="297" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="157.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[96]" valueReference="298" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="163.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[97]" valueReference="299" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="168.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[98]" valueReference="300" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="174.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[99]" valueReference="301" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="180.0"/>
    </ScalarVariable>
    <ScalarVariable name="left_lower_roller_force_x" valueReference="302" description="force of the strip on the left lower roller, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="left_lower_roller_force_y" valueReference="303" description="force of the strip on the left lower roller, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="right_lower_roller_force_x" valueReference="304" description="force of the strip on the right lower roller, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="right_lower_roller_force_y" valueReference="305" description="force of the strip on the right lower roller, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="upper_roller_force_x" valueReference="306" description="force of the strip on the upper roller, x component (its y component is clamping_force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="entry_guide_force" valueReference="307" description="force of the strip on the entry guide (its left end held at its height), upward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="exit_guide_force" valueReference="308" description="force of the strip on the grip across the draw (its right end held at its height), upward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="max_wear_depth" valueReference="309" description="largest wear depth over all roller nodes, whatever the stations" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="max_penetration" valueReference="310" description="largest penetration of a roller node" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="newton_iterations" valueReference="311" description="Newton iterations of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="increments" valueReference="312" description="internal increments of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="converged" valueReference="313" description="the last step converged" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="mu0" valueReference="314" description="friction coefficient of the virgin surface" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.144"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a1" valueReference="315" description="mu(alpha) coefficient of alpha^1: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="-6.66e-10"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a2" valueReference="316" description="mu(alpha) coefficient of alpha^2: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a3" valueReference="317" description="mu(alpha) coefficient of alpha^3: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a4" valueReference="318" description="mu(alpha) coefficient of alpha^4: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a5" valueReference="319" description="mu(alpha) coefficient of alpha^5: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="320" description="0: alpha = accumulated slip, 1: alpha = frictional work density" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="K_over_H" valueReference="321" description="Archard wear coefficient over hardness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/Pa" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_normal" valueReference="322" description="normal penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="1000000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_tangential" valueReference="323" description="tangential penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="20000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="E" valueReference="324" description="Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="210000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu" valueReference="325" description="Poisson&apos;s ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_k" valueReference="326" description="sigma_y = k (eps0 + eps_p)^n: k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="536000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_eps0" valueReference="327" description="sigma_y = k (eps0 + eps_p)^n: eps0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0033"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_n" valueReference="328" description="sigma_y = k (eps0 + eps_p)^n: n" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.21"/>
    </ScalarVariable>
    <ScalarVariable name="width" valueReference="329" description="out-of-plane width that turns forces per unit thickness into newtons" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_refinement" valueReference="330" description="element subdivision factor of the meshes" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="max_increment" valueReference="331" description="largest internal increment of the load parameter (time)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_increments_per_step" valueReference="332" description="a step needing more internal increments returns fmi2Discard (bounded work per doStep)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="newton_tolerance" valueReference="333" description="relative residual tolerance of Newton&apos;s method" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="contact_discretization" valueReference="334" description="0: node-to-segment (the report&apos;s method), 1: segment-to-segment mortar" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
