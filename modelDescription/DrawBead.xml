<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wearsim draw bead simulator" guid="{4ad43962-0a72-773c-0e2d-0594b1ce119d}" description="Report 3.3: a strip bent by three fixed rigid rollers and drawn through them, with mu(alpha) friction and Archard wear on the rollers" generationTool="wearsim 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <Unit name="rad">
      <BaseUnit/>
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
    <ScalarVariable name="bead_displacement" valueReference="1" description="travel of the upper roller downward, the bead depth (bead_control = 0)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_force" valueReference="2" description="force pressing the upper roller down (bead_control = 1)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pulling_reaction" valueReference="3" description="drawing force F_D: the pull on the strip&apos;s right end" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="clamping_force" valueReference="4" description="clamping force F_C: the force of the strip on the upper roller, upward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mu_avg" valueReference="5" description="sum |t_T| A / sum t_N A over the roller nodes in contact" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[1]" valueReference="6" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[2]" valueReference="7" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[3]" valueReference="8" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[4]" valueReference="9" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[5]" valueReference="10" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[6]" valueReference="11" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[7]" valueReference="12" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[8]" valueReference="13" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[9]" valueReference="14" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[10]" valueReference="15" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[11]" valueReference="16" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[12]" valueReference="17" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[13]" valueReference="18" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[14]" valueReference="19" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[15]" valueReference="20" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[16]" valueReference="21" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[17]" valueReference="22" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[18]" valueReference="23" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[19]" valueReference="24" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[20]" valueReference="25" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[21]" valueReference="26" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[22]" valueReference="27" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[23]" valueReference="28" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[24]" valueReference="29" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[25]" valueReference="30" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[26]" valueReference="31" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[27]" valueReference="32" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[28]" valueReference="33" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[29]" valueReference="34" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[30]" valueReference="35" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[31]" valueReference="36" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[32]" valueReference="37" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[33]" valueReference="38" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[34]" valueReference="39" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[35]" valueReference="40" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[36]" valueReference="41" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[37]" valueReference="42" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[38]" valueReference="43" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[39]" valueReference="44" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[40]" valueReference="45" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[41]" valueReference="46" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[42]" valueReference="47" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[43]" valueReference="48" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[44]" valueReference="49" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[45]" valueReference="50" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[46]" valueReference="51" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[47]" valueReference="52" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[48]" valueReference="53" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[49]" valueReference="54" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[50]" valueReference="55" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[51]" valueReference="56" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[52]" valueReference="57" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[53]" valueReference="58" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[54]" valueReference="59" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[55]" valueReference="60" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[56]" valueReference="61" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[57]" valueReference="62" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[58]" valueReference="63" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[59]" valueReference="64" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[60]" valueReference="65" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[61]" valueReference="66" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[62]" valueReference="67" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[63]" valueReference="68" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[64]" valueReference="69" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[65]" valueReference="70" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[66]" valueReference="71" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[67]" valueReference="72" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[68]" valueReference="73" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[69]" valueReference="74" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[70]" valueReference="75" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[71]" valueReference="76" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[72]" valueReference="77" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[73]" valueReference="78" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[74]" valueReference="79" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[75]" valueReference="80" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[76]" valueReference="81" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[77]" valueReference="82" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[78]" valueReference="83" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[79]" valueReference="84" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[80]" valueReference="85" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[81]" valueReference="86" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[82]" valueReference="87" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[83]" valueReference="88" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[84]" valueReference="89" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[85]" valueReference="90" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[86]" valueReference="91" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[87]" valueReference="92" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[88]" valueReference="93" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[89]" valueReference="94" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[90]" valueReference="95" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[91]" valueReference="96" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[92]" valueReference="97" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[93]" valueReference="98" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[94]" valueReference="99" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[95]" valueReference="100" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[96]" valueReference="101" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[97]" valueReference="102" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[98]" valueReference="103" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[99]" valueReference="104" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[100]" valueReference="105" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[101]" valueReference="106" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[102]" valueReference="107" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[103]" valueReference="108" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[104]" valueReference="109" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[105]" valueReference="110" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[106]" valueReference="111" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[107]" valueReference="112" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[108]" valueReference="113" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[109]" valueReference="114" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[110]" valueReference="115" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[111]" valueReference="116" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[112]" valueReference="117" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[113]" valueReference="118" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[114]" valueReference="119" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[115]" valueReference="120" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[116]" valueReference="121" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[117]" valueReference="122" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[118]" valueReference="123" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[119]" valueReference="124" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[120]" valueReference="125" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[121]" valueReference="126" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[122]" valueReference="127" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[123]" valueReference="128" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[124]" valueReference="129" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[125]" valueReference="130" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[126]" valueReference="131" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[127]" valueReference="132" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[128]" valueReference="133" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[129]" valueReference="134" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[130]" valueReference="135" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[131]" valueReference="136" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[132]" valueReference="137" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[133]" valueReference="138" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[134]" valueReference="139" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[135]" valueReference="140" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[136]" valueReference="141" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[137]" valueReference="142" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[138]" valueReference="143" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[139]" valueReference="144" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[140]" valueReference="145" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[141]" valueReference="146" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[142]" valueReference="147" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[143]" valueReference="148" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[144]" valueReference="149" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[145]" valueReference="150" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[146]" valueReference="151" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[147]" valueReference="152" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[148]" valueReference="153" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[149]" valueReference="154" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[150]" valueReference="155" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[151]" valueReference="156" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[152]" valueReference="157" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[153]" valueReference="158" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[154]" valueReference="159" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[155]" valueReference="160" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[156]" valueReference="161" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[157]" valueReference="162" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[158]" valueReference="163" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[159]" valueReference="164" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[160]" valueReference="165" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[161]" valueReference="166" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[162]" valueReference="167" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[163]" valueReference="168" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[164]" valueReference="169" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[165]" valueReference="170" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[166]" valueReference="171" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[167]" valueReference="172" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[168]" valueReference="173" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[169]" valueReference="174" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[170]" valueReference="175" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[171]" valueReference="176" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[172]" valueReference="177" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[173]" valueReference="178" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[174]" valueReference="179" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[175]" valueReference="180" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[176]" valueReference="181" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[177]" valueReference="182" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[178]" valueReference="183" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[179]" valueReference="184" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[180]" valueReference="185" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[181]" valueReference="186" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[182]" valueReference="187" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[183]" valueReference="188" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[184]" valueReference="189" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[185]" valueReference="190" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[186]" valueReference="191" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[187]" valueReference="192" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[188]" valueReference="193" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[189]" valueReference="194" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[190]" valueReference="195" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[191]" valueReference="196" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[192]" valueReference="197" description="Archard wear depth (K/H) sum t_N gamma of the roller at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[1]" valueReference="198" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[2]" valueReference="199" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[3]" valueReference="200" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[4]" valueReference="201" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[5]" valueReference="202" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[6]" valueReference="203" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[7]" valueReference="204" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[8]" valueReference="205" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[9]" valueReference="206" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[10]" valueReference="207" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[11]" valueReference="208" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[12]" valueReference="209" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[13]" valueReference="210" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[14]" valueReference="211" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[15]" valueReference="212" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[16]" valueReference="213" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[17]" valueReference="214" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[18]" valueReference="215" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[19]" valueReference="216" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[20]" valueReference="217" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[21]" valueReference="218" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[22]" valueReference="219" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[23]" valueReference="220" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[24]" valueReference="221" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[25]" valueReference="222" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[26]" valueReference="223" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[27]" valueReference="224" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[28]" valueReference="225" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[29]" valueReference="226" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[30]" valueReference="227" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[31]" valueReference="228" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[32]" valueReference="229" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[33]" valueReference="230" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[34]" valueReference="231" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[35]" valueReference="232" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[36]" valueReference="233" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[37]" valueReference="234" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[38]" valueReference="235" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[39]" valueReference="236" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[40]" valueReference="237" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[41]" valueReference="238" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[42]" valueReference="239" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[43]" valueReference="240" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[44]" valueReference="241" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[45]" valueReference="242" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[46]" valueReference="243" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[47]" valueReference="244" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[48]" valueReference="245" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[49]" valueReference="246" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[50]" valueReference="247" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[51]" valueReference="248" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[52]" valueReference="249" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[53]" valueReference="250" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[54]" valueReference="251" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[55]" valueReference="252" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[56]" valueReference="253" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[57]" valueReference="254" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[58]" valueReference="255" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[59]" valueReference="256" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[60]" valueReference="257" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[61]" valueReference="258" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[62]" valueReference="259" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[63]" valueReference="260" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[64]" valueReference="261" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[65]" valueReference="262" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[66]" valueReference="263" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[67]" valueReference="264" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[68]" valueReference="265" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[69]" valueReference="266" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[70]" valueReference="267" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[71]" valueReference="268" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[72]" valueReference="269" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[73]" valueReference="270" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[74]" valueReference="271" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[75]" valueReference="272" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[76]" valueReference="273" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[77]" valueReference="274" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[78]" valueReference="275" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[79]" valueReference="276" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[80]" valueReference="277" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[81]" valueReference="278" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[82]" valueReference="279" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[83]" valueReference="280" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[84]" valueReference="281" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[85]" valueReference="282" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[86]" valueReference="283" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[87]" valueReference="284" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[88]" valueReference="285" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[89]" valueReference="286" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[90]" valueReference="287" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[91]" valueReference="288" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[92]" valueReference="289" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[93]" valueReference="290" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[94]" valueReference="291" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[95]" valueReference="292" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[96]" valueReference="293" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[97]" valueReference="294" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[98]" valueReference="295" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[99]" valueReference="296" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[100]" valueReference="297" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[101]" valueReference="298" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[102]" valueReference="299" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[103]" valueReference="300" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[104]" valueReference="301" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[105]" valueReference="302" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[106]" valueReference="303" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[107]" valueReference="304" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[108]" valueReference="305" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[109]" valueReference="306" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[110]" valueReference="307" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[111]" valueReference="308" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[112]" valueReference="309" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[113]" valueReference="310" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[114]" valueReference="311" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[115]" valueReference="312" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[116]" valueReference="313" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[117]" valueReference="314" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[118]" valueReference="315" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[119]" valueReference="316" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[120]" valueReference="317" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[121]" valueReference="318" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[122]" valueReference="319" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[123]" valueReference="320" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[124]" valueReference="321" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[125]" valueReference="322" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[126]" valueReference="323" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[127]" valueReference="324" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[128]" valueReference="325" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[129]" valueReference="326" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[130]" valueReference="327" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[131]" valueReference="328" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[132]" valueReference="329" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[133]" valueReference="330" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[134]" valueReference="331" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[135]" valueReference="332" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[136]" valueReference="333" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[137]" valueReference="334" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[138]" valueReference="335" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[139]" valueReference="336" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[140]" valueReference="337" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[141]" valueReference="338" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[142]" valueReference="339" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[143]" valueReference="340" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[144]" valueReference="341" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[145]" valueReference="342" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[146]" valueReference="343" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[147]" valueReference="344" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[148]" valueReference="345" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[149]" valueReference="346" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[150]" valueReference="347" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[151]" valueReference="348" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[152]" valueReference="349" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[153]" valueReference="350" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[154]" valueReference="351" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[155]" valueReference="352" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[156]" valueReference="353" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[157]" valueReference="354" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[158]" valueReference="355" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[159]" valueReference="356" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[160]" valueReference="357" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[161]" valueReference="358" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[162]" valueReference="359" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[163]" valueReference="360" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[164]" valueReference="361" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[165]" valueReference="362" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[166]" valueReference="363" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[167]" valueReference="364" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[168]" valueReference="365" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[169]" valueReference="366" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[170]" valueReference="367" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[171]" valueReference="368" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[172]" valueReference="369" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[173]" valueReference="370" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[174]" valueReference="371" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[175]" valueReference="372" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[176]" valueReference="373" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[177]" valueReference="374" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[178]" valueReference="375" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[179]" valueReference="376" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[180]" valueReference="377" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[181]" valueReference="378" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[182]" valueReference="379" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[183]" valueReference="380" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[184]" valueReference="381" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[185]" valueReference="382" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[186]" valueReference="383" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[187]" valueReference="384" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[188]" valueReference="385" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[189]" valueReference="386" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[190]" valueReference="387" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[191]" valueReference="388" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_roller[192]" valueReference="389" description="roller of the station: 1 left lower, 2 upper, 3 right lower" causality="output" variability="constant" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[1]" valueReference="390" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[2]" valueReference="391" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="5.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[3]" valueReference="392" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="11.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[4]" valueReference="393" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="16.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[5]" valueReference="394" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="22.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[6]" valueReference="395" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="28.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[7]" valueReference="396" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="33.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[8]" valueReference="397" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="39.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[9]" valueReference="398" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="45.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[10]" valueReference="399" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="50.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[11]" valueReference="400" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="56.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[12]" valueReference="401" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="61.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[13]" valueReference="402" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="67.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[14]" valueReference="403" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="73.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[15]" valueReference="404" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="78.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[16]" valueReference="405" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="84.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[17]" valueReference="406" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[18]" valueReference="407" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="95.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[19]" valueReference="408" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="101.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[20]" valueReference="409" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="106.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[21]" valueReference="410" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="112.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[22]" valueReference="411" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="118.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[23]" valueReference="412" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="123.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[24]" valueReference="413" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="129.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[25]" valueReference="414" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="135.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[26]" valueReference="415" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="140.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[27]" valueReference="416" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="146.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[28]" valueReference="417" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="151.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[29]" valueReference="418" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="157.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[30]" valueReference="419" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="163.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[31]" valueReference="420" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="168.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[32]" valueReference="421" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="174.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[33]" valueReference="422" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="180.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[34]" valueReference="423" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="185.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[35]" valueReference="424" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="191.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[36]" valueReference="425" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="196.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[37]" valueReference="426" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="202.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[38]" valueReference="427" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="208.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[39]" valueReference="428" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="213.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[40]" valueReference="429" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="219.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[41]" valueReference="430" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="225.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[42]" valueReference="431" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="230.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[43]" valueReference="432" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="236.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[44]" valueReference="433" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="241.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[45]" valueReference="434" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="247.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[46]" valueReference="435" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="253.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[47]" valueReference="436" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="258.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[48]" valueReference="437" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="264.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[49]" valueReference="438" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="270.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[50]" valueReference="439" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="275.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[51]" valueReference="440" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="281.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[52]" valueReference="441" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="286.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[53]" valueReference="442" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="292.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[54]" valueReference="443" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="298.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[55]" valueReference="444" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="303.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[56]" valueReference="445" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="309.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[57]" valueReference="446" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="315.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[58]" valueReference="447" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="320.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[59]" valueReference="448" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="326.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[60]" valueReference="449" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="331.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[61]" valueReference="450" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="337.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[62]" valueReference="451" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="343.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[63]" valueReference="452" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="348.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[64]" valueReference="453" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="354.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[65]" valueReference="454" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[66]" valueReference="455" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="5.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[67]" valueReference="456" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="11.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[68]" valueReference="457" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="16.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[69]" valueReference="458" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="22.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[70]" valueReference="459" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="28.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[71]" valueReference="460" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="33.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[72]" valueReference="461" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="39.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[73]" valueReference="462" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="45.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[74]" valueReference="463" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="50.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[75]" valueReference="464" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="56.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[76]" valueReference="465" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="61.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[77]" valueReference="466" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="67.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[78]" valueReference="467" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="73.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[79]" valueReference="468" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="78.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[80]" valueReference="469" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="84.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[81]" valueReference="470" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[82]" valueReference="471" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="95.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[83]" valueReference="472" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="101.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[84]" valueReference="473" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="106.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[85]" valueReference="474" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="112.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[86]" valueReference="475" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="118.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[87]" valueReference="476" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="123.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[88]" valueReference="477" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="129.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[89]" valueReference="478" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="135.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[90]" valueReference="479" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="140.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[91]" valueReference="480" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="146.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[92]" valueReference="481" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="151.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[93]" valueReference="482" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="157.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[94]" valueReference="483" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="163.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[95]" valueReference="484" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="168.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[96]" valueReference="485" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="174.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[97]" valueReference="486" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="180.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[98]" valueReference="487" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="185.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[99]" valueReference="488" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="191.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[100]" valueReference="489" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="196.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[101]" valueReference="490" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="202.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[102]" valueReference="491" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="208.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[103]" valueReference="492" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="213.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[104]" valueReference="493" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="219.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[105]" valueReference="494" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="225.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[106]" valueReference="495" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="230.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[107]" valueReference="496" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="236.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[108]" valueReference="497" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="241.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[109]" valueReference="498" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="247.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[110]" valueReference="499" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="253.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[111]" valueReference="500" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="258.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[112]" valueReference="501" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="264.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[113]" valueReference="502" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="270.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[114]" valueReference="503" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="275.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[115]" valueReference="504" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="281.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[116]" valueReference="505" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="286.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[117]" valueReference="506" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="292.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[118]" valueReference="507" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="298.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[119]" valueReference="508" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="303.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[120]" valueReference="509" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="309.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[121]" valueReference="510" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="315.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[122]" valueReference="511" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="320.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[123]" valueReference="512" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="326.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[124]" valueReference="513" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="331.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[125]" valueReference="514" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="337.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[126]" valueReference="515" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="343.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[127]" valueReference="516" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="348.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[128]" valueReference="517" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="354.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[129]" valueReference="518" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[130]" valueReference="519" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="5.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[131]" valueReference="520" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="11.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[132]" valueReference="521" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="16.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[133]" valueReference="522" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="22.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[134]" valueReference="523" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="28.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[135]" valueReference="524" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="33.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[136]" valueReference="525" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="39.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[137]" valueReference="526" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="45.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[138]" valueReference="527" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="50.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[139]" valueReference="528" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="56.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[140]" valueReference="529" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="61.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[141]" valueReference="530" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="67.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[142]" valueReference="531" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="73.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[143]" valueReference="532" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="78.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[144]" valueReference="533" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="84.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[145]" valueReference="534" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[146]" valueReference="535" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="95.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[147]" valueReference="536" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="101.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[148]" valueReference="537" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="106.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[149]" valueReference="538" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="112.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[150]" valueReference="539" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="118.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[151]" valueReference="540" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="123.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[152]" valueReference="541" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="129.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[153]" valueReference="542" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="135.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[154]" valueReference="543" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="140.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[155]" valueReference="544" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="146.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[156]" valueReference="545" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="151.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[157]" valueReference="546" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="157.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[158]" valueReference="547" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="163.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[159]" valueReference="548" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="168.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[160]" valueReference="549" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="174.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[161]" valueReference="550" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="180.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[162]" valueReference="551" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="185.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[163]" valueReference="552" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="191.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[164]" valueReference="553" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="196.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[165]" valueReference="554" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="202.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[166]" valueReference="555" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="208.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[167]" valueReference="556" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="213.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[168]" valueReference="557" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="219.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[169]" valueReference="558" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="225.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[170]" valueReference="559" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="230.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[171]" valueReference="560" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="236.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[172]" valueReference="561" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="241.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[173]" valueReference="562" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="247.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[174]" valueReference="563" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="253.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[175]" valueReference="564" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="258.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[176]" valueReference="565" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="264.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[177]" valueReference="566" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="270.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[178]" valueReference="567" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="275.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[179]" valueReference="568" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="281.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[180]" valueReference="569" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="286.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[181]" valueReference="570" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="292.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[182]" valueReference="571" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="298.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[183]" valueReference="572" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="303.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[184]" valueReference="573" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="309.375"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[185]" valueReference="574" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="315.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[186]" valueReference="575" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="320.625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[187]" valueReference="576" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="326.25"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[188]" valueReference="577" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="331.875"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[189]" valueReference="578" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="337.5"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[190]" valueReference="579" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="343.125"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[191]" valueReference="580" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="348.75"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_angle[192]" valueReference="581" description="angle of the station on its roller, counter-clockwise from +x about the roller&apos;s centre" causality="output" variability="constant" initial="exact">
      <Real unit="deg" start="354.375"/>
    </ScalarVariable>
    <ScalarVariable name="left_lower_roller_force_x" valueReference="582" description="force of the strip on the left lower roller, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="left_lower_roller_force_y" valueReference="583" description="force of the strip on the left lower roller, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="right_lower_roller_force_x" valueReference="584" description="force of the strip on the right lower roller, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="right_lower_roller_force_y" valueReference="585" description="force of the strip on the right lower roller, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="upper_roller_force_x" valueReference="586" description="force of the strip on the upper roller, x component (its y component is clamping_force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="entry_guide_force" valueReference="587" description="force of the strip on the entry guide (its left end held at its height), upward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="exit_guide_force" valueReference="588" description="force of the strip on the grip across the draw (its right end held at its height), upward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="upper_roller_travel" valueReference="589" description="travel of the upper roller downward: bead_displacement, or what blank_holder_force pressed it to" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="left_lower_roller_rotation" valueReference="590" description="turn of the left lower roller, counter-clockwise (0 with roller_mode = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="upper_roller_rotation" valueReference="591" description="turn of the upper roller, counter-clockwise (0 with roller_mode = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="right_lower_roller_rotation" valueReference="592" description="turn of the right lower roller, counter-clockwise (0 with roller_mode = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="max_wear_depth" valueReference="593" description="largest wear depth over all roller nodes, whatever the stations" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="max_penetration" valueReference="594" description="largest penetration of a roller node" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="newton_iterations" valueReference="595" description="Newton iterations of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="increments" valueReference="596" description="internal increments of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="converged" valueReference="597" description="the last step converged" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="mu0" valueReference="598" description="friction coefficient of the virgin surface" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.144"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a1" valueReference="599" description="mu(alpha) coefficient of alpha^1: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="-6.66e-10"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a2" valueReference="600" description="mu(alpha) coefficient of alpha^2: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a3" valueReference="601" description="mu(alpha) coefficient of alpha^3: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a4" valueReference="602" description="mu(alpha) coefficient of alpha^4: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a5" valueReference="603" description="mu(alpha) coefficient of alpha^5: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="604" description="0: alpha = accumulated slip, 1: alpha = frictional work density" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="K_over_H" valueReference="605" description="Archard wear coefficient over hardness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/Pa" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_normal" valueReference="606" description="normal penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="1000000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_tangential" valueReference="607" description="tangential penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="20000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="E" valueReference="608" description="Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="210000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu" valueReference="609" description="Poisson&apos;s ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_k" valueReference="610" description="sigma_y = k (eps0 + eps_p)^n: k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="536000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_eps0" valueReference="611" description="sigma_y = k (eps0 + eps_p)^n: eps0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0033"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_n" valueReference="612" description="sigma_y = k (eps0 + eps_p)^n: n" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.21"/>
    </ScalarVariable>
    <ScalarVariable name="width" valueReference="613" description="out-of-plane width that turns forces per unit thickness into newtons" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_refinement" valueReference="614" description="element subdivision factor of the meshes" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="max_increment" valueReference="615" description="largest internal increment of the load parameter (time)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_increments_per_step" valueReference="616" description="a step needing more internal increments returns fmi2Discard (bounded work per doStep)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="newton_tolerance" valueReference="617" description="relative residual tolerance of Newton&apos;s method" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="contact_discretization" valueReference="618" description="0: node-to-segment (the report&apos;s method), 1: segment-to-segment mortar" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller_mode" valueReference="619" description="the rollers are locked (the report) or each turns freely about its axis: 0 (fixed), 1 (free)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bead_control" valueReference="620" description="the upper roller is driven by bead_displacement or pressed by blank_holder_force: 0 (displacement), 1 (force)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
