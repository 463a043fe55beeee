<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18 10:31:13.506902 by randomTrips.py UNKNOWN
<configuration>
    <begin value="0"/>
    <end value="1800"/>
    <max-distance value="1000.0"/>
    <min-distance value="100.0"/>
    <net-file value="../../../../shared/real-networks/ingolstadt21_resco/ingolstadt21_resco.net.xml"/>
    <pedestrians value="True"/>
    <period value="3.0"/>
    <seed value="43"/>
    <output-trip-file value="ingolstadt.walks.xml"/>
    <prefix value="ped"/>
</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <person id="ped0" depart="0.00">
        <walk from="-22716069#0" to="124812856#1"/>
    </person>
    <person id="ped1" depart="3.00">
        <walk from="10427692#5" to="137454133#0"/>
    </person>
    <person id="ped2" depart="6.00">
        <walk from="-32124743" to="27920078#1"/>
    </person>
    <person id="ped3" depart="9.00">
        <walk from="18809672#6" to="24634518#1"/>
    </person>
    <person id="ped4" depart="12.00">
        <walk from="160314345#2" to="201201950#4"/>
    </person>
    <person id="ped5" depart="15.00">
        <walk from="-32395414#1" to="-170018165#1"/>
    </person>
    <person id="ped6" depart="18.00">
        <walk from="26677540#0" to="-26677214#4"/>
    </person>
    <person id="ped7" depart="21.00">
        <walk from="23166741#5" to="-201950247#4"/>
    </person>
    <person id="ped8" depart="24.00">
        <walk from="201963522#0" to="25145014#1"/>
    </person>
    <person id="ped9" depart="27.00">
        <walk from="201238726#1" to="-31860333#1"/>
    </person>
    <person id="ped10" depart="30.00">
        <walk from="-24634414#0" to="201950247#7"/>
    </person>
    <person id="ped11" depart="33.00">
        <walk from="24634414#5.51" to="-160314346#0"/>
    </person>
    <person id="ped12" depart="36.00">
        <walk from="447569997#0" to="201950247#5"/>
    </person>
    <person id="ped13" depart="39.00">
        <walk from="-201201945#8" to="-224251774#0"/>
    </person>
    <person id="ped14" depart="42.00">
        <walk from="-22724699#11" to="25209894#1"/>
    </person>
    <person id="ped15" depart="45.00">
        <walk from="104010475#0" to="-160314345#4"/>
    </person>
    <person id="ped16" depart="48.00">
        <walk from="24634510#7" to="612075153#0"/>
    </person>
    <person id="ped17" depart="51.00">
        <walk from="315392062#0" to="315358242#3"/>
    </person>
    <person id="ped18" depart="54.00">
        <walk from="24634411" to="26677541"/>
    </person>
    <person id="ped19" depart="57.00">
        <walk from="24634414#4" to="-201950247#3"/>
    </person>
    <person id="ped20" depart="60.00">
        <walk from="201201953#0" to="-25145014#0"/>
    </person>
    <person id="ped21" depart="63.00">
        <walk from="-24634414#0" to="-24608845"/>
    </person>
    <person id="ped22" depart="66.00">
        <walk from="26677216#2" to="24634413#2"/>
    </person>
    <person id="ped23" depart="69.00">
        <walk from="41203918#0" to="22724699#0"/>
    </person>
    <person id="ped24" depart="72.00">
        <walk from="40888356#0" to="-24634517#17"/>
    </person>
    <person id="ped25" depart="75.00">
        <walk from="-36962701#1" to="612075153#0"/>
    </person>
    <person id="ped26" depart="78.00">
        <walk from="-24634517#3" to="10427692#8"/>
    </person>
    <person id="ped27" depart="81.00">
        <walk from="-18809672#5" to="-137132992#2"/>
    </person>
    <person id="ped28" depart="84.00">
        <walk from="160314345#5" to="32124637#1"/>
    </person>
    <person id="ped29" depart="87.00">
        <walk from="201201953#12" to="-25145014#3"/>
    </person>
    <person id="ped30" depart="90.00">
        <walk from="-22724699#11" to="-10427692#5"/>
    </person>
    <person id="ped31" depart="93.00">
        <walk from="24608845" to="-202092675.36"/>
    </person>
    <person id="ped32" depart="96.00">
        <walk from="-54169231#1" to="-129379920#0"/>
    </person>
    <person id="ped33" depart="99.00">
        <walk from="-32395414#0" to="-28111977#6"/>
    </person>
    <person id="ped34" depart="102.00">
        <walk from="201201953#0" to="23525483#0"/>
    </person>
    <person id="ped35" depart="105.00">
        <walk from="-25149001#5" to="24608845"/>
    </person>
    <person id="ped36" depart="108.00">
        <walk from="-201089423#1" to="24634411"/>
    </person>
    <person id="ped37" depart="111.00">
        <walk from="-22690206#1" to="-24634517#19"/>
    </person>
    <person id="ped38" depart="114.00">
        <walk from="22716549#0" to="-26677216#1"/>
    </person>
    <person id="ped39" depart="117.00">
        <walk from="201950259#0" to="24634506#2"/>
    </person>
    <person id="ped40" depart="120.00">
        <walk from="164078530" to="201201950#4"/>
    </person>
    <person id="ped41" depart="123.00">
        <walk from="-24634514#1" to="37681424#0"/>
    </person>
    <person id="ped42" depart="126.00">
        <walk from="201950250#0" to="-136436468#2"/>
    </person>
    <person id="ped43" depart="129.00">
        <walk from="-201950263#6" to="315358242#1"/>
    </person>
    <person id="ped44" depart="132.00">
        <walk from="24608845" to="315392062#0"/>
    </person>
    <person id="ped45" depart="135.00">
        <walk from="53396619#6" to="201950259#0"/>
    </person>
    <person id="ped46" depart="138.00">
        <walk from="24634510#0" to="164051413"/>
    </person>
    <person id="ped47" depart="141.00">
        <walk from="-25149001#4" to="-22690205#3"/>
    </person>
    <person id="ped48" depart="144.00">
        <walk from="-315392062#4" to="25145013#0"/>
    </person>
    <person id="ped49" depart="147.00">
        <walk from="-32124745" to="653473569#0"/>
    </person>
    <person id="ped50" depart="150.00">
        <walk from="-24634411" to="315358244"/>
    </person>
    <person id="ped51" depart="153.00">
        <walk from="25145014#2" to="-24634514#1"/>
    </person>
    <person id="ped52" depart="156.00">
        <walk from="31860333#1" to="-25145014#0"/>
    </person>
    <person id="ped53" depart="159.00">
        <walk from="315358242#0" to="26677540#2"/>
    </person>
    <person id="ped54" depart="162.00">
        <walk from="26677416#3" to="-26677417#0"/>
    </person>
    <person id="ped55" depart="165.00">
        <walk from="24634519" to="-25145012#4"/>
    </person>
    <person id="ped56" depart="168.00">
        <walk from="-22724699#11" to="23525483#1"/>
    </person>
    <person id="ped57" depart="171.00">
        <walk from="137132993#0" to="26677213#0"/>
    </person>
    <person id="ped58" depart="174.00">
        <walk from="-24634510#0" to="24608845"/>
    </person>
    <person id="ped59" depart="177.00">
        <walk from="233675413#1" to="18809672#0"/>
    </person>
    <person id="ped60" depart="180.00">
        <walk from="-315358254#1" to="-201201945#7"/>
    </person>
    <person id="ped61" depart="183.00">
        <walk from="-28111977#8" to="-160314351#0"/>
    </person>
    <person id="ped62" depart="186.00">
        <walk from="315358250#0" to="26677416#4"/>
    </person>
    <person id="ped63" depart="189.00">
        <walk from="-24634510#0" to="28111977#10"/>
    </person>
    <person id="ped64" depart="192.00">
        <walk from="315358252#0" to="36962701#1"/>
    </person>
    <person id="ped65" depart="195.00">
        <walk from="-201089420#1" to="286646456#0"/>
    </person>
    <person id="ped66" depart="198.00">
        <walk from="22716073" to="25209894#1"/>
    </person>
    <person id="ped67" depart="201.00">
        <walk from="22690205#3" to="-24634517#3"/>
    </person>
    <person id="ped68" depart="204.00">
        <walk from="25145014#4" to="201963522#2"/>
    </person>
    <person id="ped69" depart="207.00">
        <walk from="-28111977#1" to="25187893"/>
    </person>
    <person id="ped70" depart="210.00">
        <walk from="-24634509#7" to="-653473569#5"/>
    </person>
    <person id="ped71" depart="213.00">
        <walk from="26677416#2" to="136436468#1"/>
    </person>
    <person id="ped72" depart="216.00">
        <walk from="-22724699#11" to="-138300620#6"/>
    </person>
    <person id="ped73" depart="219.00">
        <walk from="201963522#5" to="-25145012#2"/>
    </person>
    <person id="ped74" depart="222.00">
        <walk from="23436553#4" to="138300620#0"/>
    </person>
    <person id="ped75" depart="225.00">
        <walk from="170018165#0" to="-24634518#1"/>
    </person>
    <person id="ped76" depart="228.00">
        <walk from="-26677540#1" to="-201950250#1"/>
    </person>
    <person id="ped77" depart="231.00">
        <walk from="-201963522#4" to="-653473569#0"/>
    </person>
    <person id="ped78" depart="234.00">
        <walk from="233675413#0" to="-24634508"/>
    </person>
    <person id="ped79" depart="237.00">
        <walk from="22690205#3" to="201089423#2"/>
    </person>
    <person id="ped80" depart="240.00">
        <walk from="-136436466" to="24634506#2"/>
    </person>
    <person id="ped81" depart="243.00">
        <walk from="-25145012#3" to="391891458#0"/>
    </person>
    <person id="ped82" depart="246.00">
        <walk from="-26677216#0" to="-315358253#1"/>
    </person>
    <person id="ped83" depart="249.00">
        <walk from="-26677416#7" to="-202092675.36"/>
    </person>
    <person id="ped84" depart="252.00">
        <walk from="-24634516#1" to="-201963533#5"/>
    </person>
    <person id="ped85" depart="255.00">
        <walk from="-26642362#0" to="-201963522#0"/>
    </person>
    <person id="ped86" depart="258.00">
        <walk from="315358253#0" to="104012170"/>
    </person>
    <person id="ped87" depart="261.00">
        <walk from="-653473569#1" to="-23525483#6"/>
    </person>
    <person id="ped88" depart="264.00">
        <walk from="22724699#2" to="24634506#0"/>
    </person>
    <person id="ped89" depart="267.00">
        <walk from="-201950250#1" to="-26677541"/>
    </person>
    <person id="ped90" depart="270.00">
        <walk from="-26642363" to="25187891"/>
    </person>
    <person id="ped91" depart="273.00">
        <walk from="201956820" to="160314346#0"/>
    </person>
    <person id="ped92" depart="276.00">
        <walk from="25117391#0" to="-23436553#3"/>
    </person>
    <person id="ped93" depart="279.00">
        <walk from="-25187891" to="201963533#4"/>
    </person>
    <person id="ped94" depart="282.00">
        <walk from="54169231#0" to="286646456#0"/>
    </person>
    <person id="ped95" depart="285.00">
        <walk from="-224251776#1" to="612075153#1"/>
    </person>
    <person id="ped96" depart="288.00">
        <walk from="10427692#5" to="24634517#17"/>
    </person>
    <person id="ped97" depart="291.00">
        <walk from="-25145012#5" to="22690205#0"/>
    </person>
    <person id="ped98" depart="294.00">
        <walk from="-137454133#0" to="25187893"/>
    </person>
    <person id="ped99" depart="297.00">
        <walk from="-25149001#4" to="-23525483#5"/>
    </person>
    <person id="ped100" depart="300.00">
        <walk from="-164051413" to="-23436553#1"/>
    </person>
    <person id="ped101" depart="303.00">
        <walk from="24608845" to="-224892361#6"/>
    </person>
    <person id="ped102" depart="306.00">
        <walk from="26677214#4" to="-315358254#1"/>
    </person>
    <person id="ped103" depart="309.00">
        <walk from="-201201945#6" to="36962701#0"/>
    </person>
    <person id="ped104" depart="312.00">
        <walk from="201238726#1" to="24634518#2"/>
    </person>
    <person id="ped105" depart="315.00">
        <walk from="-26642362#2" to="-25187892"/>
    </person>
    <person id="ped106" depart="318.00">
        <walk from="-393420106#1" to="201963522#3"/>
    </person>
    <person id="ped107" depart="321.00">
        <walk from="4942389#1" to="-315358248#1"/>
    </person>
    <person id="ped108" depart="324.00">
        <walk from="-129379921#1" to="26677214#0"/>
    </person>
    <person id="ped109" depart="327.00">
        <walk from="201963537#1" to="-32999434#1"/>
    </person>
    <person id="ped110" depart="330.00">
        <walk from="-25117391#2" to="-612075153#1"/>
    </person>
    <person id="ped111" depart="333.00">
        <walk from="-28111977#6" to="201963522#6"/>
    </person>
    <person id="ped112" depart="336.00">
        <walk from="-26678225" to="137132993#0"/>
    </person>
    <person id="ped113" depart="339.00">
        <walk from="-201201945#8" to="-26678225"/>
    </person>
    <person id="ped114" depart="342.00">
        <walk from="-137454133#1" to="612075153#0"/>
    </person>
    <person id="ped115" depart="345.00">
        <walk from="-24634510#8" to="-10427692#8"/>
    </person>
    <person id="ped116" depart="348.00">
        <walk from="201238718#1" to="-160314345#4"/>
    </person>
    <person id="ped117" depart="351.00">
        <walk from="201201950#1" to="32124634"/>
    </person>
    <person id="ped118" depart="354.00">
        <walk from="-174800513" to="129379921#0"/>
    </person>
    <person id="ped119" depart="357.00">
        <walk from="-224892361#1" to="-174800513"/>
    </person>
    <person id="ped120" depart="360.00">
        <walk from="23525483#7" to="24693977#0"/>
    </person>
    <person id="ped121" depart="363.00">
        <walk from="-54169231#2" to="-315358248#1"/>
    </person>
    <person id="ped122" depart="366.00">
        <walk from="24634517#17" to="201963522#1"/>
    </person>
    <person id="ped123" depart="369.00">
        <walk from="-32124745" to="386687242"/>
    </person>
    <person id="ped124" depart="372.00">
        <walk from="-53396619#2" to="201201945#8"/>
    </person>
    <person id="ped125" depart="375.00">
        <walk from="201950259#4" to="-164078530"/>
    </person>
    <person id="ped126" depart="378.00">
        <walk from="-201950247#4" to="-26677214#2"/>
    </person>
    <person id="ped127" depart="381.00">
        <walk from="25187895#0" to="24634516#1"/>
    </person>
    <person id="ped128" depart="384.00">
        <walk from="24634510#1" to="160314346#0"/>
    </person>
    <person id="ped129" depart="387.00">
        <walk from="24634517#13" to="-136728347#4"/>
    </person>
    <person id="ped130" depart="390.00">
        <walk from="-25117391#2" to="-129379920#1"/>
    </person>
    <person id="ped131" depart="393.00">
        <walk from="129379925" to="-24608844"/>
    </person>
    <person id="ped132" depart="396.00">
        <walk from="18809672#5" to="-201963533#0"/>
    </person>
    <person id="ped133" depart="399.00">
        <walk from="-447569998#1" to="315358244"/>
    </person>
    <person id="ped134" depart="402.00">
        <walk from="201963537#1" to="104012170"/>
    </person>
    <person id="ped135" depart="405.00">
        <walk from="-24634517#7" to="286646456#0"/>
    </person>
    <person id="ped136" depart="408.00">
        <walk from="315358245.27" to="386687232#0"/>
    </person>
    <person id="ped137" depart="411.00">
        <walk from="-315358254#1" to="-224892339#3"/>
    </person>
    <person id="ped138" depart="414.00">
        <walk from="-129379918#1" to="201201945#2"/>
    </person>
    <person id="ped139" depart="417.00">
        <walk from="233675413#1" to="18813598#2"/>
    </person>
    <person id="ped140" depart="420.00">
        <walk from="32124744" to="233675413#4"/>
    </person>
    <person id="ped141" depart="423.00">
        <walk from="-24634516#1" to="10427692#7"/>
    </person>
    <person id="ped142" depart="426.00">
        <walk from="40888356#0" to="-22716073"/>
    </person>
    <person id="ped143" depart="429.00">
        <walk from="201956821#0" to="168702040#4"/>
    </person>
    <person id="ped144" depart="432.00">
        <walk from="-201950247#3" to="26677216#2"/>
    </person>
    <person id="ped145" depart="435.00">
        <walk from="-26677417#1" to="22724699#2"/>
    </person>
    <person id="ped146" depart="438.00">
        <walk from="137132994#0" to="160314351#1"/>
    </person>
    <person id="ped147" depart="441.00">
        <walk from="10427692#6" to="-138300620#6"/>
    </person>
    <person id="ped148" depart="444.00">
        <walk from="26642362#4" to="24608845"/>
    </person>
    <person id="ped149" depart="447.00">
        <walk from="40888359" to="23436553#4"/>
    </person>
    <person id="ped150" depart="450.00">
        <walk from="-24634517#5" to="201234440"/>
    </person>
    <person id="ped151" depart="453.00">
        <walk from="22716069#2" to="-25190140#2"/>
    </person>
    <person id="ped152" depart="456.00">
        <walk from="-24634510#15" to="-137454133#1"/>
    </person>
    <person id="ped153" depart="459.00">
        <walk from="315358251#1" to="-31395281"/>
    </person>
    <person id="ped154" depart="462.00">
        <walk from="-24634505" to="-25145014#3"/>
    </person>
    <person id="ped155" depart="465.00">
        <walk from="25209894#0" to="653473569#3"/>
    </person>
    <person id="ped156" depart="468.00">
        <walk from="-24634511" to="-40888350"/>
    </person>
    <person id="ped157" depart="471.00">
        <walk from="-32124745" to="24634413#0"/>
    </person>
    <person id="ped158" depart="474.00">
        <walk from="-24634505" to="26677216#1"/>
    </person>
    <person id="ped159" depart="477.00">
        <walk from="-40888354#2" to="26677416#3"/>
    </person>
    <person id="ped160" depart="480.00">
        <walk from="201238729#1" to="24634517#17"/>
    </person>
    <person id="ped161" depart="483.00">
        <walk from="22716072#4" to="25145013#1"/>
    </person>
    <person id="ped162" depart="486.00">
        <walk from="24634510#7" to="25190140#2"/>
    </person>
    <person id="ped163" depart="489.00">
        <walk from="-37681425#6" to="-23525483#7"/>
    </person>
    <person id="ped164" depart="492.00">
        <walk from="-24634518#2" to="26642363"/>
    </person>
    <person id="ped165" depart="495.00">
        <walk from="24634510#6" to="24634509#0"/>
    </person>
    <person id="ped166" depart="498.00">
        <walk from="25145014#0" to="-31860333#2"/>
    </person>
    <person id="ped167" depart="501.00">
        <walk from="233675413#4" to="24634510#9"/>
    </person>
    <person id="ped168" depart="504.00">
        <walk from="-24634518#0" to="-201963533#4"/>
    </person>
    <person id="ped169" depart="507.00">
        <walk from="25145012#1" to="-24634517#7"/>
    </person>
    <person id="ped170" depart="510.00">
        <walk from="-201963522#5" to="-28111977#9"/>
    </person>
    <person id="ped171" depart="513.00">
        <walk from="201238718#0" to="4942389#0"/>
    </person>
    <person id="ped172" depart="516.00">
        <walk from="138300620#0" to="160314345#3"/>
    </person>
    <person id="ped173" depart="519.00">
        <walk from="53396619#4" to="32124744"/>
    </person>
    <person id="ped174" depart="522.00">
        <walk from="-26677216#0" to="-224892361#2"/>
    </person>
    <person id="ped175" depart="525.00">
        <walk from="201950250#0" to="24634505"/>
    </person>
    <person id="ped176" depart="528.00">
        <walk from="-10427692#8" to="-224251776#1"/>
    </person>
    <person id="ped177" depart="531.00">
        <walk from="24634517#17" to="24634517#8"/>
    </person>
    <person id="ped178" depart="534.00">
        <walk from="-36962701#1" to="202092675"/>
    </person>
    <person id="ped179" depart="537.00">
        <walk from="-26677214#3" to="160314345#5"/>
    </person>
    <person id="ped180" depart="540.00">
        <walk from="201201953#0" to="315358250#1"/>
    </person>
    <person id="ped181" depart="543.00">
        <walk from="-173203413#7" to="-104010328"/>
    </person>
    <person id="ped182" depart="546.00">
        <walk from="-26677216#4" to="53396619#1"/>
    </person>
    <person id="ped183" depart="549.00">
        <walk from="-201201945#6" to="201238729#3"/>
    </person>
    <person id="ped184" depart="552.00">
        <walk from="-201089420#1" to="-137454133#5"/>
    </person>
    <person id="ped185" depart="555.00">
        <walk from="233675413#4" to="24693977#0"/>
    </person>
    <person id="ped186" depart="558.00">
        <walk from="-22690206#1" to="-31860333#0"/>
    </person>
    <person id="ped187" depart="561.00">
        <walk from="170018165#1" to="24634517#6"/>
    </person>
    <person id="ped188" depart="564.00">
        <walk from="37386279" to="26677539"/>
    </person>
    <person id="ped189" depart="567.00">
        <walk from="201950247#5" to="24634414#5.51"/>
    </person>
    <person id="ped190" depart="570.00">
        <walk from="40888354#2" to="386687235"/>
    </person>
    <person id="ped191" depart="573.00">
        <walk from="201963522#3" to="23525483#7"/>
    </person>
    <person id="ped192" depart="576.00">
        <walk from="26677539" to="28319300#0"/>
    </person>
    <person id="ped193" depart="579.00">
        <walk from="174800513" to="201201945#8"/>
    </person>
    <person id="ped194" depart="582.00">
        <walk from="41203918#0" to="-26676668"/>
    </person>
    <person id="ped195" depart="585.00">
        <walk from="-31395281" to="653473569#1"/>
    </person>
    <person id="ped196" depart="588.00">
        <walk from="201201953#10" to="25187891"/>
    </person>
    <person id="ped197" depart="591.00">
        <walk from="104010354" to="-201963533#4"/>
    </person>
    <person id="ped198" depart="594.00">
        <walk from="-201201945#8" to="-170018165#2.164"/>
    </person>
    <person id="ped199" depart="597.00">
        <walk from="-137132992#2" to="18809672#6"/>
    </person>
    <person id="ped200" depart="600.00">
        <walk from="-233675413#1" to="-26642363"/>
    </person>
    <person id="ped201" depart="603.00">
        <walk from="-24634411" to="164078530"/>
    </person>
    <person id="ped202" depart="606.00">
        <walk from="176550246" to="-233675413#3"/>
    </person>
    <person id="ped203" depart="609.00">
        <walk from="25209894#1" to="18809672#2"/>
    </person>
    <person id="ped204" depart="612.00">
        <walk from="-36962701#0" to="-201950247#4"/>
    </person>
    <person id="ped205" depart="615.00">
        <walk from="-25187896" to="201963533#0"/>
    </person>
    <person id="ped206" depart="618.00">
        <walk from="24608845" to="37386279"/>
    </person>
    <person id="ped207" depart="621.00">
        <walk from="-26677216#0" to="-201950263#6"/>
    </person>
    <person id="ped208" depart="624.00">
        <walk from="26677214#0" to="-315358251#1"/>
    </person>
    <person id="ped209" depart="627.00">
        <walk from="54169231#2" to="26677540#2"/>
    </person>
    <person id="ped210" depart="630.00">
        <walk from="201201935#0" to="10427692#2"/>
    </person>
    <person id="ped211" depart="633.00">
        <walk from="-22724699#6" to="-26642362#5"/>
    </person>
    <person id="ped212" depart="636.00">
        <walk from="-137454133#1" to="-24634506#1"/>
    </person>
    <person id="ped213" depart="639.00">
        <walk from="26677214#0" to="-129379920#0"/>
    </person>
    <person id="ped214" depart="642.00">
        <walk from="-201238726#0" to="-24634516#0"/>
    </person>
    <person id="ped215" depart="645.00">
        <walk from="26677539" to="201950250#0"/>
    </person>
    <person id="ped216" depart="648.00">
        <walk from="136436468#0" to="315358242#2"/>
    </person>
    <person id="ped217" depart="651.00">
        <walk from="24634521#2" to="-201201945#1"/>
    </person>
    <person id="ped218" depart="654.00">
        <walk from="-24634509#7" to="104010354"/>
    </person>
    <person id="ped219" depart="657.00">
        <walk from="-201201945#6" to="-201238718#0"/>
    </person>
    <person id="ped220" depart="660.00">
        <walk from="26677540#0" to="-26677216#2"/>
    </person>
    <person id="ped221" depart="663.00">
        <walk from="-315358246" to="25117391#0"/>
    </person>
    <person id="ped222" depart="666.00">
        <walk from="233675413#7" to="104012170"/>
    </person>
    <person id="ped223" depart="669.00">
        <walk from="-25145012#1" to="10427692#8"/>
    </person>
    <person id="ped224" depart="672.00">
        <walk from="26677542#0" to="201950250#2"/>
    </person>
    <person id="ped225" depart="675.00">
        <walk from="315358242#3" to="26677540#1"/>
    </person>
    <person id="ped226" depart="678.00">
        <walk from="32999435" to="160314346#1"/>
    </person>
    <person id="ped227" depart="681.00">
        <walk from="-170018165#2.164" to="-201950259#6"/>
    </person>
    <person id="ped228" depart="684.00">
        <walk from="25187895#1" to="-25145014#1"/>
    </person>
    <person id="ped229" depart="687.00">
        <walk from="24634514#0" to="10427692#0"/>
    </person>
    <person id="ped230" depart="690.00">
        <walk from="25209894#1" to="-25122731#1"/>
    </person>
    <person id="ped231" depart="693.00">
        <walk from="-24634516#0" to="25145014#2"/>
    </person>
    <person id="ped232" depart="696.00">
        <walk from="-32999434#1" to="201956821#1.68"/>
    </person>
    <person id="ped233" depart="699.00">
        <walk from="201950263#7" to="136436468#0"/>
    </person>
    <person id="ped234" depart="702.00">
        <walk from="-201201945#0.78" to="138300620#0"/>
    </person>
    <person id="ped235" depart="705.00">
        <walk from="-28111977#7" to="-201963522#3"/>
    </person>
    <person id="ped236" depart="708.00">
        <walk from="306431419" to="26677216#0"/>
    </person>
    <person id="ped237" depart="711.00">
        <walk from="137133006#0" to="24634517#17"/>
    </person>
    <person id="ped238" depart="714.00">
        <walk from="233675413#0" to="24634516#0"/>
    </person>
    <person id="ped239" depart="717.00">
        <walk from="137133006#0" to="24634510#7"/>
    </person>
    <person id="ped240" depart="720.00">
        <walk from="24634517#18" to="26677216#2"/>
    </person>
    <person id="ped241" depart="723.00">
        <walk from="-201201945#6" to="23166741#2"/>
    </person>
    <person id="ped242" depart="726.00">
        <walk from="25136986" to="201963522#2"/>
    </person>
    <person id="ped243" depart="729.00">
        <walk from="201950247#0" to="-26677416#7"/>
    </person>
    <person id="ped244" depart="732.00">
        <walk from="-10427692#6" to="-18813598#1"/>
    </person>
    <person id="ped245" depart="735.00">
        <walk from="-18813598#7" to="653473569#2"/>
    </person>
    <person id="ped246" depart="738.00">
        <walk from="124812857#0" to="22716073"/>
    </person>
    <person id="ped247" depart="741.00">
        <walk from="315358242#2" to="24693977#1"/>
    </person>
    <person id="ped248" depart="744.00">
        <walk from="-22690206#0" to="-26642362#2"/>
    </person>
    <person id="ped249" depart="747.00">
        <walk from="-24634507" to="233675413#1"/>
    </person>
    <person id="ped250" depart="750.00">
        <walk from="-24634506#2" to="51857516#1"/>
    </person>
    <person id="ped251" depart="753.00">
        <walk from="24634517#13" to="-28111977#7"/>
    </person>
    <person id="ped252" depart="756.00">
        <walk from="-170018165#2.164" to="224892361#2"/>
    </person>
    <person id="ped253" depart="759.00">
        <walk from="-24634506#2" to="-201950247#0"/>
    </person>
    <person id="ped254" depart="762.00">
        <walk from="24608845" to="136436466"/>
    </person>
    <person id="ped255" depart="765.00">
        <walk from="-26677417#1" to="201950259#4"/>
    </person>
    <person id="ped256" depart="768.00">
        <walk from="128906555" to="201143839"/>
    </person>
    <person id="ped257" depart="771.00">
        <walk from="233675413#0" to="23525483#1"/>
    </person>
    <person id="ped258" depart="774.00">
        <walk from="-26678225" to="129379921#1"/>
    </person>
    <person id="ped259" depart="777.00">
        <walk from="24634505" to="160314345#1"/>
    </person>
    <person id="ped260" depart="780.00">
        <walk from="-53396619#5" to="172488483#0"/>
    </person>
    <person id="ped261" depart="783.00">
        <walk from="-315358246" to="315358245.27"/>
    </person>
    <person id="ped262" depart="786.00">
        <walk from="-201950250#2" to="266565295#5"/>
    </person>
    <person id="ped263" depart="789.00">
        <walk from="24634510#9" to="24634519"/>
    </person>
    <person id="ped264" depart="792.00">
        <walk from="-315358253#1" to="-25187896"/>
    </person>
    <person id="ped265" depart="795.00">
        <walk from="-120125554" to="31860333#2"/>
    </person>
    <person id="ped266" depart="798.00">
        <walk from="-25145012#5" to="-37681425#4"/>
    </person>
    <person id="ped267" depart="801.00">
        <walk from="201963533#5" to="-233675413#8"/>
    </person>
    <person id="ped268" depart="804.00">
        <walk from="-25122731#1" to="-201963533#4"/>
    </person>
    <person id="ped269" depart="807.00">
        <walk from="24634517#17" to="137454133#0"/>
    </person>
    <person id="ped270" depart="810.00">
        <walk from="26642362#1" to="-24634510#15"/>
    </person>
    <person id="ped271" depart="813.00">
        <walk from="-136436468#0" to="447569997#0"/>
    </person>
    <person id="ped272" depart="816.00">
        <walk from="-37681425#6" to="24634518#0"/>
    </person>
    <person id="ped273" depart="819.00">
        <walk from="24634516#0" to="201201953#10"/>
    </person>
    <person id="ped274" depart="822.00">
        <walk from="-201201945#6" to="-22690206#0"/>
    </person>
    <person id="ped275" depart="825.00">
        <walk from="-25145014#0" to="25190140#2"/>
    </person>
    <person id="ped276" depart="828.00">
        <walk from="-31860333#2" to="-26642362#2"/>
    </person>
    <person id="ped277" depart="831.00">
        <walk from="-32395414#1" to="201238726#0.117"/>
    </person>
    <person id="ped278" depart="834.00">
        <walk from="-28111977#7" to="-24634511"/>
    </person>
    <person id="ped279" depart="837.00">
        <walk from="-653473569#5" to="-24634417"/>
    </person>
    <person id="ped280" depart="840.00">
        <walk from="24634508" to="-24634413#1"/>
    </person>
    <person id="ped281" depart="843.00">
        <walk from="201963522#1" to="233675413#2"/>
    </person>
    <person id="ped282" depart="846.00">
        <walk from="-26642362#3" to="24634517#9"/>
    </person>
    <person id="ped283" depart="849.00">
        <walk from="201238718#0" to="-24634414#3"/>
    </person>
    <person id="ped284" depart="852.00">
        <walk from="24634519" to="201143840"/>
    </person>
    <person id="ped285" depart="855.00">
        <walk from="138300620#0" to="201201953#10"/>
    </person>
    <person id="ped286" depart="858.00">
        <walk from="10427692#8" to="201201945#3"/>
    </person>
    <person id="ped287" depart="861.00">
        <walk from="-18809672#4" to="-25145012#0"/>
    </person>
    <person id="ped288" depart="864.00">
        <walk from="-53396619#1" to="-201950247#5"/>
    </person>
    <person id="ped289" depart="867.00">
        <walk from="23436553#3" to="-32999434#1"/>
    </person>
    <person id="ped290" depart="870.00">
        <walk from="26642362#1" to="201238726#0"/>
    </person>
    <person id="ped291" depart="873.00">
        <walk from="224892361#7" to="22716073"/>
    </person>
    <person id="ped292" depart="876.00">
        <walk from="286646456#0" to="-224251774#0"/>
    </person>
    <person id="ped293" depart="879.00">
        <walk from="-24634413#1" to="-24634517#19"/>
    </person>
    <person id="ped294" depart="882.00">
        <walk from="24634510#9" to="104010439#1"/>
    </person>
    <person id="ped295" depart="885.00">
        <walk from="-315358245" to="24634511"/>
    </person>
    <person id="ped296" depart="888.00">
        <walk from="-53396619#6" to="-26677216#4"/>
    </person>
    <person id="ped297" depart="891.00">
        <walk from="233675413#1" to="24634517#17"/>
    </person>
    <person id="ped298" depart="894.00">
        <walk from="-41203916#3" to="26677417#0"/>
    </person>
    <person id="ped299" depart="897.00">
        <walk from="24634414#0" to="25117391#2"/>
    </person>
    <person id="ped300" depart="900.00">
        <walk from="4942376" to="129379918#0"/>
    </person>
    <person id="ped301" depart="903.00">
        <walk from="129379920#1" to="26677214#0"/>
    </person>
    <person id="ped302" depart="906.00">
        <walk from="201238729#2" to="18813598#7"/>
    </person>
    <person id="ped303" depart="909.00">
        <walk from="25145012#0" to="31395281"/>
    </person>
    <person id="ped304" depart="912.00">
        <walk from="-315358242#0" to="315358250#0"/>
    </person>
    <person id="ped305" depart="915.00">
        <walk from="-24634415" to="-26677216#2"/>
    </person>
    <person id="ped306" depart="918.00">
        <walk from="201950250#1" to="26677216#2"/>
    </person>
    <person id="ped307" depart="921.00">
        <walk from="-233675413#1" to="201963533#1"/>
    </person>
    <person id="ped308" depart="924.00">
        <walk from="37681425#5" to="-25122731#1"/>
    </person>
    <person id="ped309" depart="927.00">
        <walk from="-26677216#2" to="201201945#1"/>
    </person>
    <person id="ped310" depart="930.00">
        <walk from="-25187895#0" to="10427692#4"/>
    </person>
    <person id="ped311" depart="933.00">
        <walk from="-25145012#0" to="-22879845"/>
    </person>
    <person id="ped312" depart="936.00">
        <walk from="-25187892" to="25149219#1"/>
    </person>
    <person id="ped313" depart="939.00">
        <walk from="-24634510#0" to="18809672#2"/>
    </person>
    <person id="ped314" depart="942.00">
        <walk from="54169231#2" to="129379925"/>
    </person>
    <person id="ped315" depart="945.00">
        <walk from="22716069#1" to="201234440"/>
    </person>
    <person id="ped316" depart="948.00">
        <walk from="-40888350" to="-4942389#0"/>
    </person>
    <person id="ped317" depart="951.00">
        <walk from="18809673#0" to="25209894#1"/>
    </person>
    <person id="ped318" depart="954.00">
        <walk from="285716192#0" to="-25187896"/>
    </person>
    <person id="ped319" depart="957.00">
        <walk from="28319300#3" to="-233675413#1"/>
    </person>
    <person id="ped320" depart="960.00">
        <walk from="-22716069#1" to="-28111977#0"/>
    </person>
    <person id="ped321" depart="963.00">
        <walk from="128906555" to="28111977#4"/>
    </person>
    <person id="ped322" depart="966.00">
        <walk from="-201963522#5" to="-26642363"/>
    </person>
    <person id="ped323" depart="969.00">
        <walk from="-24634516#1" to="28319300#3"/>
    </person>
    <person id="ped324" depart="972.00">
        <walk from="-201963533#4" to="26642362#2"/>
    </person>
    <person id="ped325" depart="975.00">
        <walk from="-25190140#1" to="26642362#1"/>
    </person>
    <person id="ped326" depart="978.00">
        <walk from="129379918#0" to="136436466"/>
    </person>
    <person id="ped327" depart="981.00">
        <walk from="170425366#0" to="25145012#0"/>
    </person>
    <person id="ped328" depart="984.00">
        <walk from="-201238726#0.98" to="22716072#4"/>
    </person>
    <person id="ped329" depart="987.00">
        <walk from="-399835085#0" to="36962701#0"/>
    </person>
    <person id="ped330" depart="990.00">
        <walk from="315392062#0" to="-31395281"/>
    </person>
    <person id="ped331" depart="993.00">
        <walk from="-25145012#3" to="32999110#0"/>
    </person>
    <person id="ped332" depart="996.00">
        <walk from="201963533#1" to="-201963533#4"/>
    </person>
    <person id="ped333" depart="999.00">
        <walk from="53396619#4" to="315358253#0"/>
    </person>
    <person id="ped334" depart="1002.00">
        <walk from="-28111977#7" to="25145014#2"/>
    </person>
    <person id="ped335" depart="1005.00">
        <walk from="-25190140#2" to="24634521#0"/>
    </person>
    <person id="ped336" depart="1008.00">
        <walk from="201956821#0" to="-653473569#2"/>
    </person>
    <person id="ped337" depart="1011.00">
        <walk from="-23436553#1" to="124812856#1"/>
    </person>
    <person id="ped338" depart="1014.00">
        <walk from="386687239#1" to="201201945#3"/>
    </person>
    <person id="ped339" depart="1017.00">
        <walk from="172488483#0" to="53396619#4"/>
    </person>
    <person id="ped340" depart="1020.00">
        <walk from="24634509#0" to="26677213#0"/>
    </person>
    <person id="ped341" depart="1023.00">
        <walk from="104012170" to="233675413#7"/>
    </person>
    <person id="ped342" depart="1026.00">
        <walk from="174800513" to="-160314345#0"/>
    </person>
    <person id="ped343" depart="1029.00">
        <walk from="24634506#1" to="54169231#1"/>
    </person>
    <person id="ped344" depart="1032.00">
        <walk from="-25187895#1" to="32124743"/>
    </person>
    <person id="ped345" depart="1035.00">
        <walk from="23525483#0" to="-160314345#2"/>
    </person>
    <person id="ped346" depart="1038.00">
        <walk from="-10427692#2" to="-18813598#6"/>
    </person>
    <person id="ped347" depart="1041.00">
        <walk from="176550246" to="25145014#1"/>
    </person>
    <person id="ped348" depart="1044.00">
        <walk from="-315392062#4" to="32124743"/>
    </person>
    <person id="ped349" depart="1047.00">
        <walk from="201201953#0" to="315358253#0"/>
    </person>
    <person id="ped350" depart="1050.00">
        <walk from="22716072#4" to="201963535"/>
    </person>
    <person id="ped351" depart="1053.00">
        <walk from="32124634" to="-315358251#1"/>
    </person>
    <person id="ped352" depart="1056.00">
        <walk from="-22690206#1" to="-233675413#1"/>
    </person>
    <person id="ped353" depart="1059.00">
        <walk from="-136436466" to="-104010328"/>
    </person>
    <person id="ped354" depart="1062.00">
        <walk from="-24634516#1" to="-25145011#2"/>
    </person>
    <person id="ped355" depart="1065.00">
        <walk from="-24634414#4" to="-160314351#1"/>
    </person>
    <person id="ped356" depart="1068.00">
        <walk from="-24693977#0" to="-653473569#5"/>
    </person>
    <person id="ped357" depart="1071.00">
        <walk from="53396619#6" to="137685155#0"/>
    </person>
    <person id="ped358" depart="1074.00">
        <walk from="-28111977#7" to="26642362#3"/>
    </person>
    <person id="ped359" depart="1077.00">
        <walk from="286646456#1" to="-40888359"/>
    </person>
    <person id="ped360" depart="1080.00">
        <walk from="24634509#0" to="-24634517#12"/>
    </person>
    <person id="ped361" depart="1083.00">
        <walk from="-22690205#1" to="315358253#2"/>
    </person>
    <person id="ped362" depart="1086.00">
        <walk from="-25145012#0" to="-23436553#1"/>
    </person>
    <person id="ped363" depart="1089.00">
        <walk from="-25145011#2" to="-24634521#1"/>
    </person>
    <person id="ped364" depart="1092.00">
        <walk from="24608846#0" to="-24634417"/>
    </person>
    <person id="ped365" depart="1095.00">
        <walk from="10427692#8" to="-201963522#4"/>
    </person>
    <person id="ped366" depart="1098.00">
        <walk from="-28111977#7" to="24634516#2"/>
    </person>
    <person id="ped367" depart="1101.00">
        <walk from="201201953#12" to="170425366#0"/>
    </person>
    <person id="ped368" depart="1104.00">
        <walk from="-25187889" to="23436553#0"/>
    </person>
    <person id="ped369" depart="1107.00">
        <walk from="-23525483#0" to="22724699#0"/>
    </person>
    <person id="ped370" depart="1110.00">
        <walk from="-26677214#4" to="-315358248#1"/>
    </person>
    <person id="ped371" depart="1113.00">
        <walk from="-24608846#0" to="53396619#3"/>
    </person>
    <person id="ped372" depart="1116.00">
        <walk from="25187893" to="-18813598#7"/>
    </person>
    <person id="ped373" depart="1119.00">
        <walk from="-233675413#6" to="-24608846#0"/>
    </person>
    <person id="ped374" depart="1122.00">
        <walk from="-37681424#1" to="-23525483#0"/>
    </person>
    <person id="ped375" depart="1125.00">
        <walk from="-233675413#3" to="201238726#0.117"/>
    </person>
    <person id="ped376" depart="1128.00">
        <walk from="168702040#2" to="-32124744"/>
    </person>
    <person id="ped377" depart="1131.00">
        <walk from="-24608845" to="201143839"/>
    </person>
    <person id="ped378" depart="1134.00">
        <walk from="24634414#2" to="24634517#19"/>
    </person>
    <person id="ped379" depart="1137.00">
        <walk from="201201950#1" to="233675413#1"/>
    </person>
    <person id="ped380" depart="1140.00">
        <walk from="31860333#0" to="-24634510#18"/>
    </person>
    <person id="ped381" depart="1143.00">
        <walk from="-26677214#5" to="-201201945#0"/>
    </person>
    <person id="ped382" depart="1146.00">
        <walk from="-24634519" to="37681425#7"/>
    </person>
    <person id="ped383" depart="1149.00">
        <walk from="23166741#0" to="-26677540#1"/>
    </person>
    <person id="ped384" depart="1152.00">
        <walk from="-201201945#7" to="201201953#0"/>
    </person>
    <person id="ped385" depart="1155.00">
        <walk from="201950250#2" to="-40888354#1"/>
    </person>
    <person id="ped386" depart="1158.00">
        <walk from="-28111977#5" to="653473569#0"/>
    </person>
    <person id="ped387" depart="1161.00">
        <walk from="160314345#2" to="176550249#4"/>
    </person>
    <person id="ped388" depart="1164.00">
        <walk from="-25149001#5" to="-233675413#1"/>
    </person>
    <person id="ped389" depart="1167.00">
        <walk from="201963537#1" to="160314351#1"/>
    </person>
    <person id="ped390" depart="1170.00">
        <walk from="24634511" to="31395281"/>
    </person>
    <person id="ped391" depart="1173.00">
        <walk from="128361109#1" to="-201238726#0"/>
    </person>
    <person id="ped392" depart="1176.00">
        <walk from="-173169611#0" to="22690206#2"/>
    </person>
    <person id="ped393" depart="1179.00">
        <walk from="201201945#3" to="40888351#1"/>
    </person>
    <person id="ped394" depart="1182.00">
        <walk from="-201201945#1" to="129379920#0"/>
    </person>
    <person id="ped395" depart="1185.00">
        <walk from="-24634518#1" to="-23436553#4"/>
    </person>
    <person id="ped396" depart="1188.00">
        <walk from="-40888354#1" to="174800513"/>
    </person>
    <person id="ped397" depart="1191.00">
        <walk from="-37386279" to="4942389#1"/>
    </person>
    <person id="ped398" depart="1194.00">
        <walk from="201238718#1" to="-160314345#5"/>
    </person>
    <person id="ped399" depart="1197.00">
        <walk from="-25145014#0" to="653473569#0"/>
    </person>
    <person id="ped400" depart="1200.00">
        <walk from="28361235#0" to="40888356#0"/>
    </person>
    <person id="ped401" depart="1203.00">
        <walk from="-26677216#2" to="-22724699#2"/>
    </person>
    <person id="ped402" depart="1206.00">
        <walk from="-18809672#5" to="24634519"/>
    </person>
    <person id="ped403" depart="1209.00">
        <walk from="25145012#3" to="-26642362#3"/>
    </person>
    <person id="ped404" depart="1212.00">
        <walk from="137133006#1" to="174800513"/>
    </person>
    <person id="ped405" depart="1215.00">
        <walk from="-201950247#7" to="201089423#2"/>
    </person>
    <person id="ped406" depart="1218.00">
        <walk from="23525483#1" to="168702040#4"/>
    </person>
    <person id="ped407" depart="1221.00">
        <walk from="201201945#3" to="136436466"/>
    </person>
    <person id="ped408" depart="1224.00">
        <walk from="-315358242#2" to="-26678225"/>
    </person>
    <person id="ped409" depart="1227.00">
        <walk from="201201950#1" to="386687242"/>
    </person>
    <person id="ped410" depart="1230.00">
        <walk from="22716549#0" to="-22690206#2"/>
    </person>
    <person id="ped411" depart="1233.00">
        <walk from="447569997#0" to="160314345#2"/>
    </person>
    <person id="ped412" depart="1236.00">
        <walk from="-32124743" to="-25187895#0"/>
    </person>
    <person id="ped413" depart="1239.00">
        <walk from="23436553#0" to="-201201945#0"/>
    </person>
    <person id="ped414" depart="1242.00">
        <walk from="-25209894#1" to="10427692#2"/>
    </person>
    <person id="ped415" depart="1245.00">
        <walk from="-201950263#6" to="53396619#6"/>
    </person>
    <person id="ped416" depart="1248.00">
        <walk from="201201950#0" to="201950247#4"/>
    </person>
    <person id="ped417" depart="1251.00">
        <walk from="201238718#0" to="201950259#0"/>
    </person>
    <person id="ped418" depart="1254.00">
        <walk from="26678225" to="-22724699#2"/>
    </person>
    <person id="ped419" depart="1257.00">
        <walk from="136436468#1" to="23436553#3"/>
    </person>
    <person id="ped420" depart="1260.00">
        <walk from="-25145012#5" to="23525483#1"/>
    </person>
    <person id="ped421" depart="1263.00">
        <walk from="40888356#0" to="-26677216#4"/>
    </person>
    <person id="ped422" depart="1266.00">
        <walk from="-28111977#1" to="201238730"/>
    </person>
    <person id="ped423" depart="1269.00">
        <walk from="-315358254#1" to="-286646456#0"/>
    </person>
    <person id="ped424" depart="1272.00">
        <walk from="-22716072#3" to="-24608845"/>
    </person>
    <person id="ped425" depart="1275.00">
        <walk from="-24634414#2" to="24634517#18"/>
    </person>
    <person id="ped426" depart="1278.00">
        <walk from="-653473569#1" to="-160314345#0"/>
    </person>
    <person id="ped427" depart="1281.00">
        <walk from="-40888356#6" to="25117391#2"/>
    </person>
    <person id="ped428" depart="1284.00">
        <walk from="176550249#3" to="201201950#4"/>
    </person>
    <person id="ped429" depart="1287.00">
        <walk from="-129379921#0" to="26677216#3"/>
    </person>
    <person id="ped430" depart="1290.00">
        <walk from="25145012#1" to="-28111977#5"/>
    </person>
    <person id="ped431" depart="1293.00">
        <walk from="201238724" to="-612075153#1"/>
    </person>
    <person id="ped432" depart="1296.00">
        <walk from="653473569#1" to="-201963533#1.145"/>
    </person>
    <person id="ped433" depart="1299.00">
        <walk from="-26642362#2" to="120125554"/>
    </person>
    <person id="ped434" depart="1302.00">
        <walk from="-26642362#3" to="25145012#0"/>
    </person>
    <person id="ped435" depart="1305.00">
        <walk from="-315392062#4" to="-233675413#8"/>
    </person>
    <person id="ped436" depart="1308.00">
        <walk from="-25145012#2" to="24634517#8"/>
    </person>
    <person id="ped437" depart="1311.00">
        <walk from="25145012#3" to="24634510#7"/>
    </person>
    <person id="ped438" depart="1314.00">
        <walk from="-201201945#1" to="-23436553#4"/>
    </person>
    <person id="ped439" depart="1317.00">
        <walk from="201950247#5" to="-26677216#1"/>
    </person>
    <person id="ped440" depart="1320.00">
        <walk from="24634517#6" to="37681424#0"/>
    </person>
    <person id="ped441" depart="1323.00">
        <walk from="-40888359" to="24634510#16"/>
    </person>
    <person id="ped442" depart="1326.00">
        <walk from="25145014#2" to="-201963533#1"/>
    </person>
    <person id="ped443" depart="1329.00">
        <walk from="-24634413#1" to="24634416"/>
    </person>
    <person id="ped444" depart="1332.00">
        <walk from="23525483#0" to="-24634518#2"/>
    </person>
    <person id="ped445" depart="1335.00">
        <walk from="-201963522#0" to="128361102#0"/>
    </person>
    <person id="ped446" depart="1338.00">
        <walk from="32124743" to="10425609#1"/>
    </person>
    <person id="ped447" depart="1341.00">
        <walk from="-201238726#0.98" to="-24634517#7"/>
    </person>
    <person id="ped448" depart="1344.00">
        <walk from="-233675413#0" to="-23525483#6"/>
    </person>
    <person id="ped449" depart="1347.00">
        <walk from="24634414#5" to="202070434#2"/>
    </person>
    <person id="ped450" depart="1350.00">
        <walk from="-24634521#0" to="-201963533#5"/>
    </person>
    <person id="ped451" depart="1353.00">
        <walk from="160314351#1" to="-201089420#1"/>
    </person>
    <person id="ped452" depart="1356.00">
        <walk from="26677216#1" to="-24634415"/>
    </person>
    <person id="ped453" depart="1359.00">
        <walk from="-25190140#2" to="24634517#8"/>
    </person>
    <person id="ped454" depart="1362.00">
        <walk from="22716072#4" to="24634509#1"/>
    </person>
    <person id="ped455" depart="1365.00">
        <walk from="25209894#0" to="-25145012#4"/>
    </person>
    <person id="ped456" depart="1368.00">
        <walk from="53396619#4" to="-315358246"/>
    </person>
    <person id="ped457" depart="1371.00">
        <walk from="18809672#0" to="-201963522#3"/>
    </person>
    <person id="ped458" depart="1374.00">
        <walk from="25190140#2" to="-233675413#8"/>
    </person>
    <person id="ped459" depart="1377.00">
        <walk from="26642362#2" to="-24634510#18"/>
    </person>
    <person id="ped460" depart="1380.00">
        <walk from="-201238726#0" to="31860333#3"/>
    </person>
    <person id="ped461" depart="1383.00">
        <walk from="37681425#0" to="28111977#9"/>
    </person>
    <person id="ped462" depart="1386.00">
        <walk from="-32395414#1" to="22690205#3"/>
    </person>
    <person id="ped463" depart="1389.00">
        <walk from="-315358257#0.26" to="26678225"/>
    </person>
    <person id="ped464" depart="1392.00">
        <walk from="-224892339#3" to="-224892361#8"/>
    </person>
    <person id="ped465" depart="1395.00">
        <walk from="-201238718#0" to="-26677539"/>
    </person>
    <person id="ped466" depart="1398.00">
        <walk from="-25209894#0" to="23436553#4"/>
    </person>
    <person id="ped467" depart="1401.00">
        <walk from="24634517#1" to="30482614"/>
    </person>
    <person id="ped468" depart="1404.00">
        <walk from="-315358253#0" to="25145014#0"/>
    </person>
    <person id="ped469" depart="1407.00">
        <walk from="-233675413#8" to="-24634514#1"/>
    </person>
    <person id="ped470" depart="1410.00">
        <walk from="201234440" to="28319300#3"/>
    </person>
    <person id="ped471" depart="1413.00">
        <walk from="37681424#1" to="26642362#3"/>
    </person>
    <person id="ped472" depart="1416.00">
        <walk from="-53396619#5" to="-24693977#1"/>
    </person>
    <person id="ped473" depart="1419.00">
        <walk from="-160314351#0" to="-24634414#3"/>
    </person>
    <person id="ped474" depart="1422.00">
        <walk from="32124634" to="315358253#1"/>
    </person>
    <person id="ped475" depart="1425.00">
        <walk from="160314345#1" to="201201950#0"/>
    </person>
    <person id="ped476" depart="1428.00">
        <walk from="24634414#4" to="-201950247#5"/>
    </person>
    <person id="ped477" depart="1431.00">
        <walk from="-170018165#2.210" to="315358257#0"/>
    </person>
    <person id="ped478" depart="1434.00">
        <walk from="-25117391#1" to="137454133#2"/>
    </person>
    <person id="ped479" depart="1437.00">
        <walk from="-24634414#4" to="315358242#3"/>
    </person>
    <person id="ped480" depart="1440.00">
        <walk from="-173203413#7" to="53396619#5"/>
    </person>
    <person id="ped481" depart="1443.00">
        <walk from="-24634517#16" to="27920078#1"/>
    </person>
    <person id="ped482" depart="1446.00">
        <walk from="40888360#0" to="201201953#4"/>
    </person>
    <person id="ped483" depart="1449.00">
        <walk from="26677216#0" to="-315358252#1"/>
    </person>
    <person id="ped484" depart="1452.00">
        <walk from="129379920#0" to="-201950250#0"/>
    </person>
    <person id="ped485" depart="1455.00">
        <walk from="-26677216#1" to="-25117417#1"/>
    </person>
    <person id="ped486" depart="1458.00">
        <walk from="272042145" to="201238718#0"/>
    </person>
    <person id="ped487" depart="1461.00">
        <walk from="-315358245" to="201950247#0"/>
    </person>
    <person id="ped488" depart="1464.00">
        <walk from="-28111977#10" to="-218647954"/>
    </person>
    <person id="ped489" depart="1467.00">
        <walk from="201963535" to="24634416"/>
    </person>
    <person id="ped490" depart="1470.00">
        <walk from="160314345#4" to="-25145011#2"/>
    </person>
    <person id="ped491" depart="1473.00">
        <walk from="-24634510#0" to="202070434#2"/>
    </person>
    <person id="ped492" depart="1476.00">
        <walk from="201201950#1" to="-26678225"/>
    </person>
    <person id="ped493" depart="1479.00">
        <walk from="-24634511" to="22716069#1"/>
    </person>
    <person id="ped494" depart="1482.00">
        <walk from="-32395464" to="201963522#4"/>
    </person>
    <person id="ped495" depart="1485.00">
        <walk from="24634414#3" to="26677216#0"/>
    </person>
    <person id="ped496" depart="1488.00">
        <walk from="22724699#3" to="22716549#0"/>
    </person>
    <person id="ped497" depart="1491.00">
        <walk from="-174800513" to="23166741#2"/>
    </person>
    <person id="ped498" depart="1494.00">
        <walk from="-160314345#2" to="26677214#4"/>
    </person>
    <person id="ped499" depart="1497.00">
        <walk from="-22724699#2" to="-224892361#6"/>
    </person>
    <person id="ped500" depart="1500.00">
        <walk from="136436468#1" to="25117391#2"/>
    </person>
    <person id="ped501" depart="1503.00">
        <walk from="201201935#0" to="26642362#0"/>
    </person>
    <person id="ped502" depart="1506.00">
        <walk from="-25145012#4" to="-10427692#6"/>
    </person>
    <person id="ped503" depart="1509.00">
        <walk from="-170425366#6" to="137132994#0"/>
    </person>
    <person id="ped504" depart="1512.00">
        <walk from="-54169231#1" to="24634510#9"/>
    </person>
    <person id="ped505" depart="1515.00">
        <walk from="24634519" to="22716069#2"/>
    </person>
    <person id="ped506" depart="1518.00">
        <walk from="201238729#1" to="25136986"/>
    </person>
    <person id="ped507" depart="1521.00">
        <walk from="51857518#1" to="160314351#0"/>
    </person>
    <person id="ped508" depart="1524.00">
        <walk from="137132994#0" to="22724699#2"/>
    </person>
    <person id="ped509" depart="1527.00">
        <walk from="124812856#0" to="-32124744"/>
    </person>
    <person id="ped510" depart="1530.00">
        <walk from="23436553#0" to="-32124744"/>
    </person>
    <person id="ped511" depart="1533.00">
        <walk from="25187889" to="-32124745"/>
    </person>
    <person id="ped512" depart="1536.00">
        <walk from="25145014#4" to="285549250#0"/>
    </person>
    <person id="ped513" depart="1539.00">
        <walk from="25145012#0" to="-26642362#1"/>
    </person>
    <person id="ped514" depart="1542.00">
        <walk from="23525483#0" to="201201945#3"/>
    </person>
    <person id="ped515" depart="1545.00">
        <walk from="201201950#0" to="315358242#1"/>
    </person>
    <person id="ped516" depart="1548.00">
        <walk from="-22716069#0" to="-24634517#3"/>
    </person>
    <person id="ped517" depart="1551.00">
        <walk from="-25145013#1" to="-201950247#6"/>
    </person>
    <person id="ped518" depart="1554.00">
        <walk from="-24634510#0" to="-25187895#0"/>
    </person>
    <person id="ped519" depart="1557.00">
        <walk from="201201953#10" to="233675413#3"/>
    </person>
    <person id="ped520" depart="1560.00">
        <walk from="201201953#2" to="285716192#0.83"/>
    </person>
    <person id="ped521" depart="1563.00">
        <walk from="-129379922" to="53396619#1"/>
    </person>
    <person id="ped522" depart="1566.00">
        <walk from="26677213#0" to="160314346#1"/>
    </person>
    <person id="ped523" depart="1569.00">
        <walk from="-26642362#1" to="23525483#0"/>
    </person>
    <person id="ped524" depart="1572.00">
        <walk from="24634414#3" to="315392062#0"/>
    </person>
    <person id="ped525" depart="1575.00">
        <walk from="-24634413#0" to="402600768#0"/>
    </person>
    <person id="ped526" depart="1578.00">
        <walk from="25145013#1" to="-22690205#3"/>
    </person>
    <person id="ped527" depart="1581.00">
        <walk from="-24634517#17" to="136436468#1"/>
    </person>
    <person id="ped528" depart="1584.00">
        <walk from="-315358242#0" to="-54169231#2"/>
    </person>
    <person id="ped529" depart="1587.00">
        <walk from="53396619#6" to="-22724699#11"/>
    </person>
    <person id="ped530" depart="1590.00">
        <walk from="-160314351#0" to="25117391#0"/>
    </person>
    <person id="ped531" depart="1593.00">
        <walk from="18813598#8" to="10427692#0"/>
    </person>
    <person id="ped532" depart="1596.00">
        <walk from="-18813598#7" to="25145014#2"/>
    </person>
    <person id="ped533" depart="1599.00">
        <walk from="-201963522#2" to="201201935#0"/>
    </person>
    <person id="ped534" depart="1602.00">
        <walk from="-26677540#2" to="160314346#0"/>
    </person>
    <person id="ped535" depart="1605.00">
        <walk from="24634510#6" to="24634509#1"/>
    </person>
    <person id="ped536" depart="1608.00">
        <walk from="315358252#0" to="-173203413#7"/>
    </person>
    <person id="ped537" depart="1611.00">
        <walk from="-31860333#4" to="25190140#2"/>
    </person>
    <person id="ped538" depart="1614.00">
        <walk from="-160314345#0" to="40888351#0"/>
    </person>
    <person id="ped539" depart="1617.00">
        <walk from="653473569#5" to="-28111977#9"/>
    </person>
    <person id="ped540" depart="1620.00">
        <walk from="-25145012#2" to="-24634517#7"/>
    </person>
    <person id="ped541" depart="1623.00">
        <walk from="137133006#0" to="32395414#0"/>
    </person>
    <person id="ped542" depart="1626.00">
        <walk from="-25145012#2" to="-24634506#0"/>
    </person>
    <person id="ped543" depart="1629.00">
        <walk from="24634510#6" to="201238730"/>
    </person>
    <person id="ped544" depart="1632.00">
        <walk from="201238726#0" to="37681424#0"/>
    </person>
    <person id="ped545" depart="1635.00">
        <walk from="168702040#3" to="447569997#1"/>
    </person>
    <person id="ped546" depart="1638.00">
        <walk from="-201950247#7" to="-40888354#2"/>
    </person>
    <person id="ped547" depart="1641.00">
        <walk from="202092676#0" to="37386279"/>
    </person>
    <person id="ped548" depart="1644.00">
        <walk from="-201238718#0" to="24634413#1"/>
    </person>
    <person id="ped549" depart="1647.00">
        <walk from="53396619#2" to="315358250#1"/>
    </person>
    <person id="ped550" depart="1650.00">
        <walk from="160314346#0" to="25117391#0"/>
    </person>
    <person id="ped551" depart="1653.00">
        <walk from="-201238718#1" to="-233675413#0"/>
    </person>
    <person id="ped552" depart="1656.00">
        <walk from="-201238718#0" to="-22724699#6"/>
    </person>
    <person id="ped553" depart="1659.00">
        <walk from="399835085#1" to="-201201945#0.78"/>
    </person>
    <person id="ped554" depart="1662.00">
        <walk from="129379967#0" to="-129379920#1"/>
    </person>
    <person id="ped555" depart="1665.00">
        <walk from="24634505" to="-18813598#8"/>
    </person>
    <person id="ped556" depart="1668.00">
        <walk from="-201950247#3" to="-24634507"/>
    </person>
    <person id="ped557" depart="1671.00">
        <walk from="201201950#1" to="-53396619#1"/>
    </person>
    <person id="ped558" depart="1674.00">
        <walk from="-24634516#2" to="-23436553#1"/>
    </person>
    <person id="ped559" depart="1677.00">
        <walk from="201963522#6" to="25145012#2"/>
    </person>
    <person id="ped560" depart="1680.00">
        <walk from="233675413#7" to="26677216#3"/>
    </person>
    <person id="ped561" depart="1683.00">
        <walk from="26677214#0" to="386687242"/>
    </person>
    <person id="ped562" depart="1686.00">
        <walk from="37681425#7" to="10427692#7"/>
    </person>
    <person id="ped563" depart="1689.00">
        <walk from="24634411" to="-25145013#1"/>
    </person>
    <person id="ped564" depart="1692.00">
        <walk from="24693977#1" to="201950247#5"/>
    </person>
    <person id="ped565" depart="1695.00">
        <walk from="-24634516#2" to="-22716073"/>
    </person>
    <person id="ped566" depart="1698.00">
        <walk from="160314346#0" to="40888351#0"/>
    </person>
    <person id="ped567" depart="1701.00">
        <walk from="-128361102#1" to="26642362#0"/>
    </person>
    <person id="ped568" depart="1704.00">
        <walk from="-53396619#1" to="32999435"/>
    </person>
    <person id="ped569" depart="1707.00">
        <walk from="25136986" to="-18813598#7"/>
    </person>
    <person id="ped570" depart="1710.00">
        <walk from="22716069#0" to="-22724699#2"/>
    </person>
    <person id="ped571" depart="1713.00">
        <walk from="-224892361#1" to="201950259#4"/>
    </person>
    <person id="ped572" depart="1716.00">
        <walk from="-40888351#0" to="201238718#0"/>
    </person>
    <person id="ped573" depart="1719.00">
        <walk from="201238726#0" to="25122731#0"/>
    </person>
    <person id="ped574" depart="1722.00">
        <walk from="-24634510#0" to="-23436553#1"/>
    </person>
    <person id="ped575" depart="1725.00">
        <walk from="-201201945#2" to="201201950#3"/>
    </person>
    <person id="ped576" depart="1728.00">
        <walk from="-174800513" to="224892361#7"/>
    </person>
    <person id="ped577" depart="1731.00">
        <walk from="137132994#2" to="201201945#8"/>
    </person>
    <person id="ped578" depart="1734.00">
        <walk from="28111977#9" to="201201953#12"/>
    </person>
    <person id="ped579" depart="1737.00">
        <walk from="-23436553#4" to="53396619#5"/>
    </person>
    <person id="ped580" depart="1740.00">
        <walk from="-26677214#2" to="201201953#0"/>
    </person>
    <person id="ped581" depart="1743.00">
        <walk from="26677214#5" to="129379921#0"/>
    </person>
    <person id="ped582" depart="1746.00">
        <walk from="26677213#0" to="138300620#0"/>
    </person>
    <person id="ped583" depart="1749.00">
        <walk from="36962701#0" to="54169231#0"/>
    </person>
    <person id="ped584" depart="1752.00">
        <walk from="-201238724" to="-233675413#8"/>
    </person>
    <person id="ped585" depart="1755.00">
        <walk from="-25187895#1" to="201238729#2"/>
    </person>
    <person id="ped586" depart="1758.00">
        <walk from="41203916#0" to="22690206#2"/>
    </person>
    <person id="ped587" depart="1761.00">
        <walk from="18813598#0" to="-28111977#1"/>
    </person>
    <person id="ped588" depart="1764.00">
        <walk from="-22690206#0" to="168702040#3"/>
    </person>
    <person id="ped589" depart="1767.00">
        <walk from="22690205#3" to="201963533#0"/>
    </person>
    <person id="ped590" depart="1770.00">
        <walk from="-25117391#2" to="-612075153#1"/>
    </person>
    <person id="ped591" depart="1773.00">
        <walk from="201238724" to="24634517#6"/>
    </person>
    <person id="ped592" depart="1776.00">
        <walk from="201238718#1" to="-24634521#1"/>
    </person>
    <person id="ped593" depart="1779.00">
        <walk from="-24634517#16" to="23436553#0"/>
    </person>
    <person id="ped594" depart="1782.00">
        <walk from="26677214#4" to="-26677542#0"/>
    </person>
    <person id="ped595" depart="1785.00">
        <walk from="23525483#0" to="24634506#2"/>
    </person>
    <person id="ped596" depart="1788.00">
        <walk from="22716072#0" to="-170018165#1"/>
    </person>
    <person id="ped597" depart="1791.00">
        <walk from="-18809673#6" to="201201935#0"/>
    </person>
    <person id="ped598" depart="1794.00">
        <walk from="-22724699#2" to="24634414#0"/>
    </person>
    <person id="ped599" depart="1797.00">
        <walk from="25145012#6" to="160314346#0"/>
    </person>
</routes>
