<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wearsim bending under tension" guid="{215e7654-03f0-f2b5-50d6-e1df21da3072}" description="Report 3.2: a strip pressed by a deformable blank holder on a rigid die and pulled over its corner radius, with mu(alpha) friction and Archard wear on die and blank holder" generationTool="wearsim 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="BendingUnderTension" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/Pa">
      <BaseUnit kg="-1" m="1" s="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-06"/>
    </Unit>
    <Unit name="Pa/m">
      <BaseUnit kg="1" m="-2" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0.0" stopTime="1.05" stepSize="0.0033333333333333335"/>
  <ModelVariables>
    <ScalarVariable name="tool_displacement" valueReference="0" description="displacement of the strip&apos;s pulled end (down over the die corner; along the strip for the straight variant)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_force" valueReference="1" description="blank holder force pressing the strip on the die&apos;s flat" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pulling_reaction" valueReference="2" description="force on the pulled end of the strip (F2 over the corner, F3 straight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mu_avg" valueReference="3" description="sum |t_T| A / sum t_N A over the tool nodes in contact" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[1]" valueReference="4" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[2]" valueReference="5" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[3]" valueReference="6" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[4]" valueReference="7" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[5]" valueReference="8" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[6]" valueReference="9" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[7]" valueReference="10" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[8]" valueReference="11" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[9]" valueReference="12" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[10]" valueReference="13" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[11]" valueReference="14" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[12]" valueReference="15" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[13]" valueReference="16" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[14]" valueReference="17" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[15]" valueReference="18" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[16]" valueReference="19" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[17]" valueReference="20" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[18]" valueReference="21" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[19]" valueReference="22" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[20]" valueReference="23" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[21]" valueReference="24" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[22]" valueReference="25" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[23]" valueReference="26" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[24]" valueReference="27" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[25]" valueReference="28" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[26]" valueReference="29" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[27]" valueReference="30" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[28]" valueReference="31" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[29]" valueReference="32" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[30]" valueReference="33" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[31]" valueReference="34" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[32]" valueReference="35" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[33]" valueReference="36" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[34]" valueReference="37" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[35]" valueReference="38" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[36]" valueReference="39" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[37]" valueReference="40" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[38]" valueReference="41" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[39]" valueReference="42" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[40]" valueReference="43" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[41]" valueReference="44" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[42]" valueReference="45" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[43]" valueReference="46" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[44]" valueReference="47" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[45]" valueReference="48" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[46]" valueReference="49" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[47]" valueReference="50" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[48]" valueReference="51" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[49]" valueReference="52" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[50]" valueReference="53" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[51]" valueReference="54" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[52]" valueReference="55" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[53]" valueReference="56" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[54]" valueReference="57" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[55]" valueReference="58" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[56]" valueReference="59" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[57]" valueReference="60" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[58]" valueReference="61" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[59]" valueReference="62" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[60]" valueReference="63" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[61]" valueReference="64" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[62]" valueReference="65" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[63]" valueReference="66" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[64]" valueReference="67" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[65]" valueReference="68" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[66]" valueReference="69" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[67]" valueReference="70" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[68]" valueReference="71" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[69]" valueReference="72" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[70]" valueReference="73" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[71]" valueReference="74" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[72]" valueReference="75" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[73]" valueReference="76" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[74]" valueReference="77" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[75]" valueReference="78" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[76]" valueReference="79" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[77]" valueReference="80" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[78]" valueReference="81" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[79]" valueReference="82" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[80]" valueReference="83" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[81]" valueReference="84" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[82]" valueReference="85" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[83]" valueReference="86" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[84]" valueReference="87" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[85]" valueReference="88" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[86]" valueReference="89" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[87]" valueReference="90" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[88]" valueReference="91" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[89]" valueReference="92" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[90]" valueReference="93" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[91]" valueReference="94" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[92]" valueReference="95" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[93]" valueReference="96" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[94]" valueReference="97" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[95]" valueReference="98" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[96]" valueReference="99" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[97]" valueReference="100" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[98]" valueReference="101" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[99]" valueReference="102" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[100]" valueReference="103" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[101]" valueReference="104" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[102]" valueReference="105" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[103]" valueReference="106" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[104]" valueReference="107" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[105]" valueReference="108" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[106]" valueReference="109" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[107]" valueReference="110" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[108]" valueReference="111" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[109]" valueReference="112" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[110]" valueReference="113" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[111]" valueReference="114" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[112]" valueReference="115" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[113]" valueReference="116" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[114]" valueReference="117" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[115]" valueReference="118" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[116]" valueReference="119" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[117]" valueReference="120" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[118]" valueReference="121" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[119]" valueReference="122" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[120]" valueReference="123" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[121]" valueReference="124" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[122]" valueReference="125" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[123]" valueReference="126" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[124]" valueReference="127" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[125]" valueReference="128" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[126]" valueReference="129" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[127]" valueReference="130" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[128]" valueReference="131" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[129]" valueReference="132" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[130]" valueReference="133" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[131]" valueReference="134" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[132]" valueReference="135" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[133]" valueReference="136" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[134]" valueReference="137" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[135]" valueReference="138" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[136]" valueReference="139" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[137]" valueReference="140" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[138]" valueReference="141" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[139]" valueReference="142" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth[140]" valueReference="143" description="Archard wear depth (K/H) sum t_N gamma of the die at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[1]" valueReference="144" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[2]" valueReference="145" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[3]" valueReference="146" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[4]" valueReference="147" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[5]" valueReference="148" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[6]" valueReference="149" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[7]" valueReference="150" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[8]" valueReference="151" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[9]" valueReference="152" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[10]" valueReference="153" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[11]" valueReference="154" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[12]" valueReference="155" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[13]" valueReference="156" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[14]" valueReference="157" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[15]" valueReference="158" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[16]" valueReference="159" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[17]" valueReference="160" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[18]" valueReference="161" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[19]" valueReference="162" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[20]" valueReference="163" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[21]" valueReference="164" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[22]" valueReference="165" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[23]" valueReference="166" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[24]" valueReference="167" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[25]" valueReference="168" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[26]" valueReference="169" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[27]" valueReference="170" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[28]" valueReference="171" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[29]" valueReference="172" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[30]" valueReference="173" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[31]" valueReference="174" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[32]" valueReference="175" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[33]" valueReference="176" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[34]" valueReference="177" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[35]" valueReference="178" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[36]" valueReference="179" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[37]" valueReference="180" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[38]" valueReference="181" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[39]" valueReference="182" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[40]" valueReference="183" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[41]" valueReference="184" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[42]" valueReference="185" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[43]" valueReference="186" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[44]" valueReference="187" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[45]" valueReference="188" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[46]" valueReference="189" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[47]" valueReference="190" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[48]" valueReference="191" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[49]" valueReference="192" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[50]" valueReference="193" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[51]" valueReference="194" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[52]" valueReference="195" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[53]" valueReference="196" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[54]" valueReference="197" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[55]" valueReference="198" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[56]" valueReference="199" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[57]" valueReference="200" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[58]" valueReference="201" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[59]" valueReference="202" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[60]" valueReference="203" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[61]" valueReference="204" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[62]" valueReference="205" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[63]" valueReference="206" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[64]" valueReference="207" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[65]" valueReference="208" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[66]" valueReference="209" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[67]" valueReference="210" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[68]" valueReference="211" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[69]" valueReference="212" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[70]" valueReference="213" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[71]" valueReference="214" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[72]" valueReference="215" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[73]" valueReference="216" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[74]" valueReference="217" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[75]" valueReference="218" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[76]" valueReference="219" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[77]" valueReference="220" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[78]" valueReference="221" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[79]" valueReference="222" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[80]" valueReference="223" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[81]" valueReference="224" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[82]" valueReference="225" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[83]" valueReference="226" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[84]" valueReference="227" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[85]" valueReference="228" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[86]" valueReference="229" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[87]" valueReference="230" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[88]" valueReference="231" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[89]" valueReference="232" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[90]" valueReference="233" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[91]" valueReference="234" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[92]" valueReference="235" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[93]" valueReference="236" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[94]" valueReference="237" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[95]" valueReference="238" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[96]" valueReference="239" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[97]" valueReference="240" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[98]" valueReference="241" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[99]" valueReference="242" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[100]" valueReference="243" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[101]" valueReference="244" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[102]" valueReference="245" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[103]" valueReference="246" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[104]" valueReference="247" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[105]" valueReference="248" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[106]" valueReference="249" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[107]" valueReference="250" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[108]" valueReference="251" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[109]" valueReference="252" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[110]" valueReference="253" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[111]" valueReference="254" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[112]" valueReference="255" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[113]" valueReference="256" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[114]" valueReference="257" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[115]" valueReference="258" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[116]" valueReference="259" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[117]" valueReference="260" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[118]" valueReference="261" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[119]" valueReference="262" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[120]" valueReference="263" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[121]" valueReference="264" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[122]" valueReference="265" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[123]" valueReference="266" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[124]" valueReference="267" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[125]" valueReference="268" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[126]" valueReference="269" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[127]" valueReference="270" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[128]" valueReference="271" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[129]" valueReference="272" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[130]" valueReference="273" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[131]" valueReference="274" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[132]" valueReference="275" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[133]" valueReference="276" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[134]" valueReference="277" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[135]" valueReference="278" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[136]" valueReference="279" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[137]" valueReference="280" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[138]" valueReference="281" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[139]" valueReference="282" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_measure[140]" valueReference="283" description="the report&apos;s unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[1]" valueReference="284" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[2]" valueReference="285" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0004906767432741797"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[3]" valueReference="286" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0009813534865483608"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[4]" valueReference="287" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0014720302298225404"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[5]" valueReference="288" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0019627069730967206"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[6]" valueReference="289" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0024533837163709005"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[7]" valueReference="290" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0029440604596450808"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[8]" valueReference="291" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.003434737202919261"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[9]" valueReference="292" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00392541394619344"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[10]" valueReference="293" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004416090689467621"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[11]" valueReference="294" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004906767432741802"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[12]" valueReference="295" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0053974441760159825"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[13]" valueReference="296" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005888120919290162"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[14]" valueReference="297" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006378797662564343"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[15]" valueReference="298" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006869474405838522"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[16]" valueReference="299" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007360151149112703"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[17]" valueReference="300" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.007850827892386883"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[18]" valueReference="301" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.008341701744510288"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[19]" valueReference="302" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.008832575596633694"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[20]" valueReference="303" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.009323449448757098"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[21]" valueReference="304" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.009814323300880504"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[22]" valueReference="305" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01030519715300391"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[23]" valueReference="306" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.010796071005127316"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[24]" valueReference="307" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01128694485725072"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[25]" valueReference="308" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.011777818709374126"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[26]" valueReference="309" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.012268692561497532"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[27]" valueReference="310" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.012759566413620936"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[28]" valueReference="311" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.013250440265744342"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[29]" valueReference="312" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.013741314117867746"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[30]" valueReference="313" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01423218796999115"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[31]" valueReference="314" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.014723061822114556"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[32]" valueReference="315" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.015213935674237962"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[33]" valueReference="316" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.015704809526361368"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[34]" valueReference="317" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.016195683378484774"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[35]" valueReference="318" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01668655723060818"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[36]" valueReference="319" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01717743108273159"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[37]" valueReference="320" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.017668304934854995"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[38]" valueReference="321" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0181591787869784"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[39]" valueReference="322" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01865005263910181"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[40]" valueReference="323" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.019140926491225212"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[41]" valueReference="324" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.019631800343348615"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[42]" valueReference="325" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.020122674195472024"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[43]" valueReference="326" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02061354804759543"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[44]" valueReference="327" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.021104421899718836"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[45]" valueReference="328" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.021595295751842245"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[46]" valueReference="329" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02208616960396565"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[47]" valueReference="330" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.022577043456089057"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[48]" valueReference="331" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.023067917308212466"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[49]" valueReference="332" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02355879116033587"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[50]" valueReference="333" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02404966501245927"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[51]" valueReference="334" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02454053886458268"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[52]" valueReference="335" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.025031412716706083"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[53]" valueReference="336" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02552228656882949"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[54]" valueReference="337" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.026013160420952895"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[55]" valueReference="338" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0265040342730763"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[56]" valueReference="339" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.026994908125199703"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[57]" valueReference="340" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.027485781977323112"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[58]" valueReference="341" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.027976655829446515"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[59]" valueReference="342" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02846752968156992"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[60]" valueReference="343" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.028958403533693326"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[61]" valueReference="344" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.029449277385816732"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[62]" valueReference="345" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.029940151237940135"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[63]" valueReference="346" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03043102509006354"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[64]" valueReference="347" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.030921898942186946"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[65]" valueReference="348" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03141277279431035"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[66]" valueReference="349" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.031903646646433755"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[67]" valueReference="350" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03239452049855716"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[68]" valueReference="351" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.032885394350680566"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[69]" valueReference="352" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03337626820280397"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[70]" valueReference="353" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.033867142054927385"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[71]" valueReference="354" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03435801590705079"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[72]" valueReference="355" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03484888975917418"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[73]" valueReference="356" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0353397636112976"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[74]" valueReference="357" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.035830637463421"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[75]" valueReference="358" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.036321511315544404"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[76]" valueReference="359" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03681238516766781"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[77]" valueReference="360" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03730325901979122"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[78]" valueReference="361" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.037794132871914625"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[79]" valueReference="362" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.038285006724038034"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[80]" valueReference="363" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.038775880576161444"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[81]" valueReference="364" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03926675442828484"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[82]" valueReference="365" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03975762828040825"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[83]" valueReference="366" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04024850213253165"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[84]" valueReference="367" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04073937598465505"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[85]" valueReference="368" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04123024983677846"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[86]" valueReference="369" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04172112368890187"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[87]" valueReference="370" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04221199754102527"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[88]" valueReference="371" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.042702871393148684"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[89]" valueReference="372" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.043193745245272086"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[90]" valueReference="373" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04499094294423513"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[91]" valueReference="374" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04678814064319815"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[92]" valueReference="375" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.048585338342161194"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[93]" valueReference="376" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05038253604112423"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[94]" valueReference="377" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05217973374008727"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[95]" valueReference="378" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.053976931439050295"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[96]" valueReference="379" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.055774129138013336"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[97]" valueReference="380" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05757132683697637"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[98]" valueReference="381" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05936852453593941"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[99]" valueReference="382" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.061165722234902443"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[100]" valueReference="383" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06296291993386548"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[101]" valueReference="384" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06476011763282853"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[102]" valueReference="385" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06655731533179156"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[103]" valueReference="386" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06835451303075459"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[104]" valueReference="387" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.07015171072971763"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[105]" valueReference="388" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.07194890842868065"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[106]" valueReference="389" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.07374610612764369"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[107]" valueReference="390" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.07554330382660673"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[108]" valueReference="391" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.07734050152556976"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[109]" valueReference="392" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0791376992245328"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[110]" valueReference="393" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08093489692349583"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[111]" valueReference="394" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08273209462245887"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[112]" valueReference="395" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08452929232142191"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[113]" valueReference="396" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08632649002038494"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[114]" valueReference="397" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08812368771934798"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[115]" valueReference="398" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08992088541831102"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[116]" valueReference="399" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.09171808311727404"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[117]" valueReference="400" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.09351528081623708"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[118]" valueReference="401" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.09531247851520011"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[119]" valueReference="402" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.09710967621416317"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[120]" valueReference="403" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.09890687391312618"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[121]" valueReference="404" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.10070407161208922"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[122]" valueReference="405" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.10250126931105227"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[123]" valueReference="406" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1042984670100153"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[124]" valueReference="407" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.10609566470897834"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[125]" valueReference="408" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.10789286240794137"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[126]" valueReference="409" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1096900601069044"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[127]" valueReference="410" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.11148725780586746"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[128]" valueReference="411" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.11328445550483046"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[129]" valueReference="412" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.11508165320379353"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[130]" valueReference="413" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.11687885090275656"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[131]" valueReference="414" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.11867604860171958"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[132]" valueReference="415" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.12047324630068262"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[133]" valueReference="416" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.12227044399964565"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[134]" valueReference="417" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.12406764169860869"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[135]" valueReference="418" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.12586483939757173"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[136]" valueReference="419" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1276620370965348"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[137]" valueReference="420" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1294592347954978"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[138]" valueReference="421" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.13125643249446087"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[139]" valueReference="422" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1330536301934239"/>
    </ScalarVariable>
    <ScalarVariable name="wear_station_s[140]" valueReference="423" description="station along the die surface from the corner&apos;s lower end (corner arc, then flat)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.13485082789238692"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[1]" valueReference="424" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[2]" valueReference="425" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[3]" valueReference="426" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[4]" valueReference="427" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[5]" valueReference="428" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[6]" valueReference="429" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[7]" valueReference="430" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[8]" valueReference="431" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[9]" valueReference="432" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[10]" valueReference="433" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[11]" valueReference="434" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[12]" valueReference="435" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[13]" valueReference="436" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[14]" valueReference="437" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[15]" valueReference="438" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[16]" valueReference="439" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[17]" valueReference="440" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[18]" valueReference="441" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[19]" valueReference="442" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[20]" valueReference="443" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[21]" valueReference="444" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[22]" valueReference="445" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[23]" valueReference="446" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[24]" valueReference="447" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[25]" valueReference="448" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[26]" valueReference="449" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[27]" valueReference="450" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[28]" valueReference="451" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[29]" valueReference="452" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[30]" valueReference="453" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[31]" valueReference="454" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[32]" valueReference="455" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[33]" valueReference="456" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[34]" valueReference="457" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[35]" valueReference="458" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[36]" valueReference="459" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[37]" valueReference="460" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[38]" valueReference="461" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[39]" valueReference="462" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[40]" valueReference="463" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[41]" valueReference="464" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[42]" valueReference="465" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[43]" valueReference="466" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[44]" valueReference="467" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[45]" valueReference="468" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[46]" valueReference="469" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[47]" valueReference="470" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[48]" valueReference="471" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[49]" valueReference="472" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[50]" valueReference="473" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[51]" valueReference="474" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[52]" valueReference="475" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[53]" valueReference="476" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[54]" valueReference="477" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[55]" valueReference="478" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[56]" valueReference="479" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[57]" valueReference="480" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[58]" valueReference="481" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[59]" valueReference="482" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[60]" valueReference="483" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[61]" valueReference="484" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[62]" valueReference="485" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[63]" valueReference="486" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[64]" valueReference="487" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[65]" valueReference="488" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[66]" valueReference="489" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[67]" valueReference="490" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[68]" valueReference="491" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[69]" valueReference="492" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_wear_depth[70]" valueReference="493" description="Archard wear depth of the blank holder at the station" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[1]" valueReference="494" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.127"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[2]" valueReference="495" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.12518840579710144"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[3]" valueReference="496" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.1233768115942029"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[4]" valueReference="497" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.12156521739130435"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[5]" valueReference="498" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.11975362318840578"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[6]" valueReference="499" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.11794202898550725"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[7]" valueReference="500" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.1161304347826087"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[8]" valueReference="501" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.11431884057971015"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[9]" valueReference="502" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.1125072463768116"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[10]" valueReference="503" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.11069565217391304"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[11]" valueReference="504" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.1088840579710145"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[12]" valueReference="505" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.10707246376811594"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[13]" valueReference="506" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.1052608695652174"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[14]" valueReference="507" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.10344927536231885"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[15]" valueReference="508" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.1016376811594203"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[16]" valueReference="509" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.09982608695652173"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[17]" valueReference="510" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.09801449275362319"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[18]" valueReference="511" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.09620289855072463"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[19]" valueReference="512" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.09439130434782608"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[20]" valueReference="513" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.09257971014492752"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[21]" valueReference="514" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.09076811594202898"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[22]" valueReference="515" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.08895652173913042"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[23]" valueReference="516" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.08714492753623188"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[24]" valueReference="517" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.08533333333333332"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[25]" valueReference="518" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.08352173913043477"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[26]" valueReference="519" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.08171014492753623"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[27]" valueReference="520" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.07989855072463767"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[28]" valueReference="521" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.07808695652173911"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[29]" valueReference="522" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.07627536231884056"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[30]" valueReference="523" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.07446376811594202"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[31]" valueReference="524" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.07265217391304347"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[32]" valueReference="525" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.07084057971014492"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[33]" valueReference="526" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.06902898550724636"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[34]" valueReference="527" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.06721739130434781"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[35]" valueReference="528" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.06540579710144925"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[36]" valueReference="529" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.06359420289855071"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[37]" valueReference="530" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.06178260869565216"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[38]" valueReference="531" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.05997101449275362"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[39]" valueReference="532" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.058159420289855074"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[40]" valueReference="533" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.05634782608695653"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[41]" valueReference="534" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.054536231884057984"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[42]" valueReference="535" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.05272463768115944"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[43]" valueReference="536" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.050913043478260894"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[44]" valueReference="537" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.04910144927536235"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[45]" valueReference="538" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.047289855072463804"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[46]" valueReference="539" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.04547826086956525"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[47]" valueReference="540" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.043666666666666715"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[48]" valueReference="541" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.04185507246376817"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[49]" valueReference="542" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.040043478260869625"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[50]" valueReference="543" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.03823188405797108"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[51]" valueReference="544" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.036420289855072535"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[52]" valueReference="545" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.03460869565217399"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[53]" valueReference="546" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.032797101449275445"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[54]" valueReference="547" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.030985507246376897"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[55]" valueReference="548" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.029173913043478356"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[56]" valueReference="549" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.02736231884057981"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[57]" valueReference="550" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.025550724637681262"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[58]" valueReference="551" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.02373913043478272"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[59]" valueReference="552" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.021927536231884173"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[60]" valueReference="553" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.020115942028985628"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[61]" valueReference="554" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.018304347826087086"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[62]" valueReference="555" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.01649275362318854"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[63]" valueReference="556" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.014681159420289995"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[64]" valueReference="557" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.01286956521739145"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[65]" valueReference="558" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.011057971014492905"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[66]" valueReference="559" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00924637681159436"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[67]" valueReference="560" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.007434782608695816"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[68]" valueReference="561" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.00562318840579727"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[69]" valueReference="562" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0038115942028987253"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_station_x[70]" valueReference="563" description="blank holder station x (the die corner starts at x = 0)" causality="output" variability="constant" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.002"/>
    </ScalarVariable>
    <ScalarVariable name="back_tension" valueReference="564" description="tension of the strip between the blank holder and the corner (the friction of the flat section)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blank_holder_normal_force" valueReference="565" description="sum of the normal contact forces on the blank holder" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="max_wear_depth" valueReference="566" description="largest wear depth over all tool nodes (die and blank holder), whatever the stations" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="max_penetration" valueReference="567" description="largest penetration of a tool node" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="newton_iterations" valueReference="568" description="Newton iterations of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="increments" valueReference="569" description="internal increments of the last step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="converged" valueReference="570" description="the last step converged" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="mu0" valueReference="571" description="friction coefficient of the virgin surface" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.078"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a1" valueReference="572" description="mu(alpha) coefficient of alpha^1: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="-6.66e-10"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a2" valueReference="573" description="mu(alpha) coefficient of alpha^2: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a3" valueReference="574" description="mu(alpha) coefficient of alpha^3: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a4" valueReference="575" description="mu(alpha) coefficient of alpha^4: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_a5" valueReference="576" description="mu(alpha) coefficient of alpha^5: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="577" description="0: alpha = accumulated slip, 1: alpha = frictional work density" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="K_over_H" valueReference="578" description="Archard wear coefficient over hardness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/Pa" start="1.56e-14"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_normal" valueReference="579" description="normal penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="1000000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="penalty_tangential" valueReference="580" description="tangential penalty" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" start="10000000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="E" valueReference="581" description="Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="210000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu" valueReference="582" description="Poisson&apos;s ratio" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_k" valueReference="583" description="sigma_y = k (eps0 + eps_p)^n: k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="536000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_eps0" valueReference="584" description="sigma_y = k (eps0 + eps_p)^n: eps0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0033"/>
    </ScalarVariable>
    <ScalarVariable name="hardening_n" valueReference="585" description="sigma_y = k (eps0 + eps_p)^n: n" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.21"/>
    </ScalarVariable>
    <ScalarVariable name="width" valueReference="586" description="out-of-plane width that turns forces per unit thickness into newtons" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_refinement" valueReference="587" description="element subdivision factor of the meshes" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="max_increment" valueReference="588" description="largest internal increment of the load parameter (time)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_travel_increment" valueReference="589" description="largest change of a displacement input per internal increment, 0 for none: a step that drives further is cut into equal increments within it, so coarser communication steps give the answers of steps of this size" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="max_increments_per_step" valueReference="590" description="a step needing more internal increments returns fmi2Discard (bounded work per doStep)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="newton_tolerance" valueReference="591" description="relative residual tolerance of Newton&apos;s method" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="contact_discretization" valueReference="592" description="0: node-to-segment (the report&apos;s method), 1: segment-to-segment mortar" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stroke" valueReference="593" description="stroke number: raising it starts a new workpiece in its initial state on the worn tools (their wear and alpha carried over); the other inputs then start again from zero" causality="input" variability="discrete">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="strokes_per_simulated_stroke" valueReference="594" description="strokes each simulated stroke stands for: its wear is multiplied by this (alpha, and so mu, is not)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="update_tool_geometry" valueReference="595" description="between strokes the rigid tools&apos; surfaces move inward by their wear depth along their normals, so that the pressure and the wear redistribute" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="strokes_done" valueReference="596" description="strokes finished on the tools: simulated strokes finished (by raising stroke) times strokes_per_simulated_stroke" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="max_thinning" valueReference="597" description="largest thinning of the workpiece, 1 - current/initial length of its through-thickness material lines; past 1 - exp(-hardening_n) (plane-strain necking) a step logs a warning" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="max_plastic_strain" valueReference="598" description="largest equivalent plastic strain in the workpiece" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[1]" valueReference="599" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[2]" valueReference="600" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[3]" valueReference="601" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[4]" valueReference="602" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[5]" valueReference="603" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[6]" valueReference="604" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[7]" valueReference="605" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[8]" valueReference="606" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[9]" valueReference="607" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[10]" valueReference="608" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[11]" valueReference="609" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[12]" valueReference="610" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[13]" valueReference="611" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[14]" valueReference="612" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[15]" valueReference="613" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[16]" valueReference="614" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[17]" valueReference="615" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[18]" valueReference="616" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[19]" valueReference="617" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[20]" valueReference="618" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[21]" valueReference="619" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[22]" valueReference="620" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[23]" valueReference="621" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[24]" valueReference="622" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[25]" valueReference="623" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[26]" valueReference="624" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[27]" valueReference="625" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[28]" valueReference="626" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[29]" valueReference="627" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[30]" valueReference="628" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[31]" valueReference="629" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[32]" valueReference="630" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[33]" valueReference="631" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[34]" valueReference="632" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[35]" valueReference="633" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[36]" valueReference="634" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[37]" valueReference="635" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[38]" valueReference="636" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[39]" valueReference="637" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[40]" valueReference="638" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[41]" valueReference="639" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[42]" valueReference="640" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[43]" valueReference="641" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[44]" valueReference="642" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[45]" valueReference="643" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[46]" valueReference="644" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[47]" valueReference="645" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[48]" valueReference="646" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[49]" valueReference="647" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[50]" valueReference="648" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[51]" valueReference="649" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[52]" valueReference="650" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[53]" valueReference="651" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[54]" valueReference="652" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[55]" valueReference="653" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[56]" valueReference="654" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[57]" valueReference="655" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[58]" valueReference="656" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[59]" valueReference="657" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[60]" valueReference="658" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[61]" valueReference="659" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[62]" valueReference="660" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[63]" valueReference="661" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[64]" valueReference="662" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[65]" valueReference="663" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[66]" valueReference="664" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[67]" valueReference="665" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[68]" valueReference="666" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[69]" valueReference="667" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[70]" valueReference="668" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[71]" valueReference="669" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[72]" valueReference="670" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[73]" valueReference="671" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[74]" valueReference="672" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[75]" valueReference="673" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[76]" valueReference="674" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[77]" valueReference="675" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[78]" valueReference="676" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[79]" valueReference="677" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[80]" valueReference="678" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[81]" valueReference="679" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[82]" valueReference="680" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[83]" valueReference="681" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[84]" valueReference="682" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[85]" valueReference="683" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[86]" valueReference="684" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[87]" valueReference="685" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[88]" valueReference="686" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[89]" valueReference="687" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[90]" valueReference="688" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[91]" valueReference="689" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[92]" valueReference="690" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[93]" valueReference="691" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[94]" valueReference="692" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[95]" valueReference="693" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[96]" valueReference="694" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[97]" valueReference="695" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[98]" valueReference="696" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[99]" valueReference="697" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[100]" valueReference="698" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[101]" valueReference="699" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[102]" valueReference="700" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[103]" valueReference="701" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[104]" valueReference="702" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[105]" valueReference="703" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[106]" valueReference="704" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[107]" valueReference="705" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[108]" valueReference="706" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[109]" valueReference="707" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[110]" valueReference="708" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[111]" valueReference="709" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[112]" valueReference="710" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[113]" valueReference="711" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[114]" valueReference="712" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[115]" valueReference="713" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[116]" valueReference="714" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[117]" valueReference="715" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[118]" valueReference="716" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[119]" valueReference="717" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[120]" valueReference="718" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[121]" valueReference="719" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[122]" valueReference="720" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[123]" valueReference="721" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[124]" valueReference="722" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[125]" valueReference="723" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[126]" valueReference="724" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[127]" valueReference="725" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[128]" valueReference="726" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[129]" valueReference="727" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[130]" valueReference="728" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[131]" valueReference="729" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[132]" valueReference="730" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[133]" valueReference="731" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[134]" valueReference="732" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[135]" valueReference="733" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[136]" valueReference="734" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[137]" valueReference="735" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[138]" valueReference="736" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[139]" valueReference="737" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wear_depth_last_stroke[140]" valueReference="738" description="wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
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
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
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
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
