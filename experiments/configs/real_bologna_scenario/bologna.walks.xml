<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18 10:30:59.527470 by randomTrips.py UNKNOWN
<configuration>
    <begin value="0"/>
    <end value="1800"/>
    <max-distance value="1000.0"/>
    <min-distance value="100.0"/>
    <net-file value="../../../../shared/real-networks/bologna_acosta_peds/bologna_acosta_peds.net.xml"/>
    <pedestrians value="True"/>
    <period value="3.0"/>
    <seed value="43"/>
    <output-trip-file value="bologna.walks.xml"/>
    <prefix value="ped"/>
</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <person id="ped0" depart="0.00">
        <walk from="10" to="53[1][0]"/>
    </person>
    <person id="ped1" depart="3.00">
        <walk from="124" to="210"/>
    </person>
    <person id="ped2" depart="6.00">
        <walk from="4c" to="67"/>
    </person>
    <person id="ped3" depart="9.00">
        <walk from="206" to="22"/>
    </person>
    <person id="ped4" depart="12.00">
        <walk from="-181" to="204[1][0]"/>
    </person>
    <person id="ped5" depart="15.00">
        <walk from="28" to="58[1]"/>
    </person>
    <person id="ped6" depart="18.00">
        <walk from="204[1][1]" to="134"/>
    </person>
    <person id="ped7" depart="21.00">
        <walk from="77ab" to="72[1]"/>
    </person>
    <person id="ped8" depart="24.00">
        <walk from="220b" to="21b"/>
    </person>
    <person id="ped9" depart="27.00">
        <walk from="61" to="37"/>
    </person>
    <person id="ped10" depart="30.00">
        <walk from="220" to="33"/>
    </person>
    <person id="ped11" depart="33.00">
        <walk from="20" to="104"/>
    </person>
    <person id="ped12" depart="36.00">
        <walk from="109[1][0]+20003" to="89[1][1]"/>
    </person>
    <person id="ped13" depart="39.00">
        <walk from="77[1][0]" to="185"/>
    </person>
    <person id="ped14" depart="42.00">
        <walk from="80" to="224[0]"/>
    </person>
    <person id="ped15" depart="45.00">
        <walk from="35" to="88"/>
    </person>
    <person id="ped16" depart="48.00">
        <walk from="41" to="66"/>
    </person>
    <person id="ped17" depart="51.00">
        <walk from="83" to="19"/>
    </person>
    <person id="ped18" depart="54.00">
        <walk from="224[1]" to="53[1][1][0]"/>
    </person>
    <person id="ped19" depart="57.00">
        <walk from="135" to="38"/>
    </person>
    <person id="ped20" depart="60.00">
        <walk from="93" to="3"/>
    </person>
    <person id="ped21" depart="63.00">
        <walk from="65" to="90"/>
    </person>
    <person id="ped22" depart="66.00">
        <walk from="92" to="38"/>
    </person>
    <person id="ped23" depart="69.00">
        <walk from="113" to="120"/>
    </person>
    <person id="ped24" depart="72.00">
        <walk from="127" to="71"/>
    </person>
    <person id="ped25" depart="75.00">
        <walk from="-122" to="84"/>
    </person>
    <person id="ped26" depart="78.00">
        <walk from="97" to="12"/>
    </person>
    <person id="ped27" depart="81.00">
        <walk from="84" to="8"/>
    </person>
    <person id="ped28" depart="84.00">
        <walk from="22" to="89[0]"/>
    </person>
    <person id="ped29" depart="87.00">
        <walk from="77bc" to="20001+87[1][0]"/>
    </person>
    <person id="ped30" depart="90.00">
        <walk from="54" to="115"/>
    </person>
    <person id="ped31" depart="93.00">
        <walk from="14" to="89[0]"/>
    </person>
    <person id="ped32" depart="96.00">
        <walk from="33" to="171"/>
    </person>
    <person id="ped33" depart="99.00">
        <walk from="35" to="85"/>
    </person>
    <person id="ped34" depart="102.00">
        <walk from="189[1][1]" to="194"/>
    </person>
    <person id="ped35" depart="105.00">
        <walk from="135" to="134"/>
    </person>
    <person id="ped36" depart="108.00">
        <walk from="75" to="53cd"/>
    </person>
    <person id="ped37" depart="111.00">
        <walk from="92" to="49"/>
    </person>
    <person id="ped38" depart="114.00">
        <walk from="91" to="159"/>
    </person>
    <person id="ped39" depart="117.00">
        <walk from="135" to="153"/>
    </person>
    <person id="ped40" depart="120.00">
        <walk from="200" to="m90"/>
    </person>
    <person id="ped41" depart="123.00">
        <walk from="159" to="209"/>
    </person>
    <person id="ped42" depart="126.00">
        <walk from="109[1][0]+20003" to="-69"/>
    </person>
    <person id="ped43" depart="129.00">
        <walk from="26" to="4"/>
    </person>
    <person id="ped44" depart="132.00">
        <walk from="220b" to="86"/>
    </person>
    <person id="ped45" depart="135.00">
        <walk from="77cd" to="9"/>
    </person>
    <person id="ped46" depart="138.00">
        <walk from="34" to="171"/>
    </person>
    <person id="ped47" depart="141.00">
        <walk from="127" to="-161"/>
    </person>
    <person id="ped48" depart="144.00">
        <walk from="53[1][1][0]" to="120"/>
    </person>
    <person id="ped49" depart="147.00">
        <walk from="41" to="138"/>
    </person>
    <person id="ped50" depart="150.00">
        <walk from="203[1]b" to="-18"/>
    </person>
    <person id="ped51" depart="153.00">
        <walk from="20" to="189[1][1]"/>
    </person>
    <person id="ped52" depart="156.00">
        <walk from="171" to="121"/>
    </person>
    <person id="ped53" depart="159.00">
        <walk from="33" to="53[1][0]"/>
    </person>
    <person id="ped54" depart="162.00">
        <walk from="137" to="103"/>
    </person>
    <person id="ped55" depart="165.00">
        <walk from="173" to="53[1][1][0]"/>
    </person>
    <person id="ped56" depart="168.00">
        <walk from="179" to="44"/>
    </person>
    <person id="ped57" depart="171.00">
        <walk from="11" to="53cd"/>
    </person>
    <person id="ped58" depart="174.00">
        <walk from="56a" to="212"/>
    </person>
    <person id="ped59" depart="177.00">
        <walk from="49" to="186"/>
    </person>
    <person id="ped60" depart="180.00">
        <walk from="28" to="77[1][1]"/>
    </person>
    <person id="ped61" depart="183.00">
        <walk from="222" to="33"/>
    </person>
    <person id="ped62" depart="186.00">
        <walk from="15" to="88"/>
    </person>
    <person id="ped63" depart="189.00">
        <walk from="43[1]" to="72[1]"/>
    </person>
    <person id="ped64" depart="192.00">
        <walk from="39" to="-1b"/>
    </person>
    <person id="ped65" depart="195.00">
        <walk from="53[1][1][0]" to="84"/>
    </person>
    <person id="ped66" depart="198.00">
        <walk from="82" to="16"/>
    </person>
    <person id="ped67" depart="201.00">
        <walk from="56b" to="222"/>
    </person>
    <person id="ped68" depart="204.00">
        <walk from="17" to="219"/>
    </person>
    <person id="ped69" depart="207.00">
        <walk from="210" to="185"/>
    </person>
    <person id="ped70" depart="210.00">
        <walk from="191" to="204a[0]"/>
    </person>
    <person id="ped71" depart="213.00">
        <walk from="173" to="122"/>
    </person>
    <person id="ped72" depart="216.00">
        <walk from="69" to="197"/>
    </person>
    <person id="ped73" depart="219.00">
        <walk from="1b" to="65"/>
    </person>
    <person id="ped74" depart="222.00">
        <walk from="188" to="68"/>
    </person>
    <person id="ped75" depart="225.00">
        <walk from="160" to="210"/>
    </person>
    <person id="ped76" depart="228.00">
        <walk from="20" to="m91"/>
    </person>
    <person id="ped77" depart="231.00">
        <walk from="161" to="36"/>
    </person>
    <person id="ped78" depart="234.00">
        <walk from="224[1]" to="103"/>
    </person>
    <person id="ped79" depart="237.00">
        <walk from="66" to="15"/>
    </person>
    <person id="ped80" depart="240.00">
        <walk from="134b" to="89[0]"/>
    </person>
    <person id="ped81" depart="243.00">
        <walk from="84" to="171"/>
    </person>
    <person id="ped82" depart="246.00">
        <walk from="22" to="86"/>
    </person>
    <person id="ped83" depart="249.00">
        <walk from="135" to="17"/>
    </person>
    <person id="ped84" depart="252.00">
        <walk from="8" to="77[1][0]"/>
    </person>
    <person id="ped85" depart="255.00">
        <walk from="222" to="121"/>
    </person>
    <person id="ped86" depart="258.00">
        <walk from="77[0]" to="188"/>
    </person>
    <person id="ped87" depart="261.00">
        <walk from="59" to="17"/>
    </person>
    <person id="ped88" depart="264.00">
        <walk from="20002+89[1][0]" to="20"/>
    </person>
    <person id="ped89" depart="267.00">
        <walk from="204a[0]" to="209"/>
    </person>
    <person id="ped90" depart="270.00">
        <walk from="117" to="4c"/>
    </person>
    <person id="ped91" depart="273.00">
        <walk from="21a" to="72[1]"/>
    </person>
    <person id="ped92" depart="276.00">
        <walk from="181" to="49"/>
    </person>
    <person id="ped93" depart="279.00">
        <walk from="14" to="53[1][1][0]"/>
    </person>
    <person id="ped94" depart="282.00">
        <walk from="50" to="26"/>
    </person>
    <person id="ped95" depart="285.00">
        <walk from="218" to="9"/>
    </person>
    <person id="ped96" depart="288.00">
        <walk from="197" to="113"/>
    </person>
    <person id="ped97" depart="291.00">
        <walk from="19" to="10"/>
    </person>
    <person id="ped98" depart="294.00">
        <walk from="80" to="77[0]"/>
    </person>
    <person id="ped99" depart="297.00">
        <walk from="135" to="42"/>
    </person>
    <person id="ped100" depart="300.00">
        <walk from="138" to="77bc"/>
    </person>
    <person id="ped101" depart="303.00">
        <walk from="203[0]" to="109[0]"/>
    </person>
    <person id="ped102" depart="306.00">
        <walk from="43[0]" to="113"/>
    </person>
    <person id="ped103" depart="309.00">
        <walk from="82" to="87[1][1]"/>
    </person>
    <person id="ped104" depart="312.00">
        <walk from="4" to="165"/>
    </person>
    <person id="ped105" depart="315.00">
        <walk from="62" to="10"/>
    </person>
    <person id="ped106" depart="318.00">
        <walk from="118" to="187"/>
    </person>
    <person id="ped107" depart="321.00">
        <walk from="11" to="78[1][1]"/>
    </person>
    <person id="ped108" depart="324.00">
        <walk from="49" to="71"/>
    </person>
    <person id="ped109" depart="327.00">
        <walk from="46" to="159"/>
    </person>
    <person id="ped110" depart="330.00">
        <walk from="18" to="39"/>
    </person>
    <person id="ped111" depart="333.00">
        <walk from="67" to="41"/>
    </person>
    <person id="ped112" depart="336.00">
        <walk from="189[1][0]+20000" to="68"/>
    </person>
    <person id="ped113" depart="339.00">
        <walk from="202" to="42"/>
    </person>
    <person id="ped114" depart="342.00">
        <walk from="77ab" to="48"/>
    </person>
    <person id="ped115" depart="345.00">
        <walk from="138" to="204[1][1]"/>
    </person>
    <person id="ped116" depart="348.00">
        <walk from="77[0]" to="219"/>
    </person>
    <person id="ped117" depart="351.00">
        <walk from="-181" to="72[0]"/>
    </person>
    <person id="ped118" depart="354.00">
        <walk from="34" to="61"/>
    </person>
    <person id="ped119" depart="357.00">
        <walk from="118" to="204b[0]"/>
    </person>
    <person id="ped120" depart="360.00">
        <walk from="42" to="166"/>
    </person>
    <person id="ped121" depart="363.00">
        <walk from="53[0]" to="22"/>
    </person>
    <person id="ped122" depart="366.00">
        <walk from="224[1]" to="16"/>
    </person>
    <person id="ped123" depart="369.00">
        <walk from="60" to="-18"/>
    </person>
    <person id="ped124" depart="372.00">
        <walk from="188" to="116"/>
    </person>
    <person id="ped125" depart="375.00">
        <walk from="113" to="-18"/>
    </person>
    <person id="ped126" depart="378.00">
        <walk from="224[0]" to="11"/>
    </person>
    <person id="ped127" depart="381.00">
        <walk from="119" to="204[1][1]"/>
    </person>
    <person id="ped128" depart="384.00">
        <walk from="50" to="138"/>
    </person>
    <person id="ped129" depart="387.00">
        <walk from="46" to="30"/>
    </person>
    <person id="ped130" depart="390.00">
        <walk from="87[1][1]" to="71"/>
    </person>
    <person id="ped131" depart="393.00">
        <walk from="m90" to="197"/>
    </person>
    <person id="ped132" depart="396.00">
        <walk from="8" to="189[1][0]+20000"/>
    </person>
    <person id="ped133" depart="399.00">
        <walk from="180" to="203[1]b"/>
    </person>
    <person id="ped134" depart="402.00">
        <walk from="-1b" to="55b"/>
    </person>
    <person id="ped135" depart="405.00">
        <walk from="114" to="4"/>
    </person>
    <person id="ped136" depart="408.00">
        <walk from="109[0]" to="204[1][0]"/>
    </person>
    <person id="ped137" depart="411.00">
        <walk from="166" to="89[1][1]"/>
    </person>
    <person id="ped138" depart="414.00">
        <walk from="186" to="195"/>
    </person>
    <person id="ped139" depart="417.00">
        <walk from="187" to="120"/>
    </person>
    <person id="ped140" depart="420.00">
        <walk from="44" to="186"/>
    </person>
    <person id="ped141" depart="423.00">
        <walk from="179" to="188"/>
    </person>
    <person id="ped142" depart="426.00">
        <walk from="195" to="67"/>
    </person>
    <person id="ped143" depart="429.00">
        <walk from="153" to="12"/>
    </person>
    <person id="ped144" depart="432.00">
        <walk from="19" to="32"/>
    </person>
    <person id="ped145" depart="435.00">
        <walk from="197" to="91"/>
    </person>
    <person id="ped146" depart="438.00">
        <walk from="204[1][1]" to="134"/>
    </person>
    <person id="ped147" depart="441.00">
        <walk from="4c" to="55b"/>
    </person>
    <person id="ped148" depart="444.00">
        <walk from="17" to="41"/>
    </person>
    <person id="ped149" depart="447.00">
        <walk from="116" to="189[0]"/>
    </person>
    <person id="ped150" depart="450.00">
        <walk from="181" to="68"/>
    </person>
    <person id="ped151" depart="453.00">
        <walk from="40" to="220b"/>
    </person>
    <person id="ped152" depart="456.00">
        <walk from="204[1][1]" to="3"/>
    </person>
    <person id="ped153" depart="459.00">
        <walk from="219" to="17"/>
    </person>
    <person id="ped154" depart="462.00">
        <walk from="75" to="68"/>
    </person>
    <person id="ped155" depart="465.00">
        <walk from="20001+87[1][0]" to="201c"/>
    </person>
    <person id="ped156" depart="468.00">
        <walk from="87[1][1]" to="-181"/>
    </person>
    <person id="ped157" depart="471.00">
        <walk from="60" to="133"/>
    </person>
    <person id="ped158" depart="474.00">
        <walk from="136" to="194"/>
    </person>
    <person id="ped159" depart="477.00">
        <walk from="41" to="189[1][0]+20000"/>
    </person>
    <person id="ped160" depart="480.00">
        <walk from="222" to="220b"/>
    </person>
    <person id="ped161" depart="483.00">
        <walk from="87[0]" to="34"/>
    </person>
    <person id="ped162" depart="486.00">
        <walk from="179" to="43[0]"/>
    </person>
    <person id="ped163" depart="489.00">
        <walk from="3" to="187"/>
    </person>
    <person id="ped164" depart="492.00">
        <walk from="56a" to="-161"/>
    </person>
    <person id="ped165" depart="495.00">
        <walk from="109[1][0]+20003" to="54"/>
    </person>
    <person id="ped166" depart="498.00">
        <walk from="121" to="m90"/>
    </person>
    <person id="ped167" depart="501.00">
        <walk from="206" to="57[1]"/>
    </person>
    <person id="ped168" depart="504.00">
        <walk from="17" to="46"/>
    </person>
    <person id="ped169" depart="507.00">
        <walk from="-69" to="68"/>
    </person>
    <person id="ped170" depart="510.00">
        <walk from="173" to="133"/>
    </person>
    <person id="ped171" depart="513.00">
        <walk from="200" to="26"/>
    </person>
    <person id="ped172" depart="516.00">
        <walk from="53[1][1][0]" to="122"/>
    </person>
    <person id="ped173" depart="519.00">
        <walk from="74" to="197"/>
    </person>
    <person id="ped174" depart="522.00">
        <walk from="m90" to="2"/>
    </person>
    <person id="ped175" depart="525.00">
        <walk from="204b[0]" to="197"/>
    </person>
    <person id="ped176" depart="528.00">
        <walk from="110" to="87[1][1]"/>
    </person>
    <person id="ped177" depart="531.00">
        <walk from="36" to="59"/>
    </person>
    <person id="ped178" depart="534.00">
        <walk from="127" to="219"/>
    </person>
    <person id="ped179" depart="537.00">
        <walk from="180" to="179"/>
    </person>
    <person id="ped180" depart="540.00">
        <walk from="201" to="41"/>
    </person>
    <person id="ped181" depart="543.00">
        <walk from="68" to="90"/>
    </person>
    <person id="ped182" depart="546.00">
        <walk from="93" to="194"/>
    </person>
    <person id="ped183" depart="549.00">
        <walk from="83" to="82"/>
    </person>
    <person id="ped184" depart="552.00">
        <walk from="190" to="56a"/>
    </person>
    <person id="ped185" depart="555.00">
        <walk from="43[0]" to="200"/>
    </person>
    <person id="ped186" depart="558.00">
        <walk from="87[0]" to="224[0]"/>
    </person>
    <person id="ped187" depart="561.00">
        <walk from="161" to="204[1][0]"/>
    </person>
    <person id="ped188" depart="564.00">
        <walk from="35" to="20"/>
    </person>
    <person id="ped189" depart="567.00">
        <walk from="189[1][1]" to="42"/>
    </person>
    <person id="ped190" depart="570.00">
        <walk from="189[1][0]+20000" to="21a"/>
    </person>
    <person id="ped191" depart="573.00">
        <walk from="119" to="219"/>
    </person>
    <person id="ped192" depart="576.00">
        <walk from="189[1][1]" to="20"/>
    </person>
    <person id="ped193" depart="579.00">
        <walk from="-69" to="m90"/>
    </person>
    <person id="ped194" depart="582.00">
        <walk from="15" to="-161"/>
    </person>
    <person id="ped195" depart="585.00">
        <walk from="35" to="10"/>
    </person>
    <person id="ped196" depart="588.00">
        <walk from="32" to="85"/>
    </person>
    <person id="ped197" depart="591.00">
        <walk from="109[0]" to="212"/>
    </person>
    <person id="ped198" depart="594.00">
        <walk from="77[0]" to="161"/>
    </person>
    <person id="ped199" depart="597.00">
        <walk from="121" to="109[0]"/>
    </person>
    <person id="ped200" depart="600.00">
        <walk from="53[1][0]" to="60"/>
    </person>
    <person id="ped201" depart="603.00">
        <walk from="203[1]b" to="194"/>
    </person>
    <person id="ped202" depart="606.00">
        <walk from="68" to="71"/>
    </person>
    <person id="ped203" depart="609.00">
        <walk from="206" to="66"/>
    </person>
    <person id="ped204" depart="612.00">
        <walk from="189[1][1]" to="83"/>
    </person>
    <person id="ped205" depart="615.00">
        <walk from="57[1]" to="41"/>
    </person>
    <person id="ped206" depart="618.00">
        <walk from="20" to="89[1][1]"/>
    </person>
    <person id="ped207" depart="621.00">
        <walk from="204[1][1]" to="188"/>
    </person>
    <person id="ped208" depart="624.00">
        <walk from="71" to="195"/>
    </person>
    <person id="ped209" depart="627.00">
        <walk from="115" to="185"/>
    </person>
    <person id="ped210" depart="630.00">
        <walk from="204[1][0]" to="69"/>
    </person>
    <person id="ped211" depart="633.00">
        <walk from="69" to="57[0]"/>
    </person>
    <person id="ped212" depart="636.00">
        <walk from="56b" to="220b"/>
    </person>
    <person id="ped213" depart="639.00">
        <walk from="114" to="194"/>
    </person>
    <person id="ped214" depart="642.00">
        <walk from="57[1]" to="-1b"/>
    </person>
    <person id="ped215" depart="645.00">
        <walk from="161" to="-181"/>
    </person>
    <person id="ped216" depart="648.00">
        <walk from="28" to="119"/>
    </person>
    <person id="ped217" depart="651.00">
        <walk from="66" to="77[0]"/>
    </person>
    <person id="ped218" depart="654.00">
        <walk from="43[0]" to="204b[0]"/>
    </person>
    <person id="ped219" depart="657.00">
        <walk from="122" to="83"/>
    </person>
    <person id="ped220" depart="660.00">
        <walk from="159" to="78[1][1]"/>
    </person>
    <person id="ped221" depart="663.00">
        <walk from="200" to="28"/>
    </person>
    <person id="ped222" depart="666.00">
        <walk from="40" to="197"/>
    </person>
    <person id="ped223" depart="669.00">
        <walk from="m90" to="77[1][1]"/>
    </person>
    <person id="ped224" depart="672.00">
        <walk from="20001+87[1][0]" to="190"/>
    </person>
    <person id="ped225" depart="675.00">
        <walk from="80" to="89[0]"/>
    </person>
    <person id="ped226" depart="678.00">
        <walk from="-18" to="31"/>
    </person>
    <person id="ped227" depart="681.00">
        <walk from="51" to="3"/>
    </person>
    <person id="ped228" depart="684.00">
        <walk from="86" to="51"/>
    </person>
    <person id="ped229" depart="687.00">
        <walk from="222" to="20"/>
    </person>
    <person id="ped230" depart="690.00">
        <walk from="91" to="125"/>
    </person>
    <person id="ped231" depart="693.00">
        <walk from="114" to="165"/>
    </person>
    <person id="ped232" depart="696.00">
        <walk from="17" to="114"/>
    </person>
    <person id="ped233" depart="699.00">
        <walk from="188" to="4c"/>
    </person>
    <person id="ped234" depart="702.00">
        <walk from="21a" to="222"/>
    </person>
    <person id="ped235" depart="705.00">
        <walk from="209" to="1"/>
    </person>
    <person id="ped236" depart="708.00">
        <walk from="11" to="120"/>
    </person>
    <person id="ped237" depart="711.00">
        <walk from="72[0]" to="53[1][1][0]"/>
    </person>
    <person id="ped238" depart="714.00">
        <walk from="91" to="53[0]"/>
    </person>
    <person id="ped239" depart="717.00">
        <walk from="159" to="34"/>
    </person>
    <person id="ped240" depart="720.00">
        <walk from="48" to="18"/>
    </person>
    <person id="ped241" depart="723.00">
        <walk from="14" to="-69"/>
    </person>
    <person id="ped242" depart="726.00">
        <walk from="82" to="190"/>
    </person>
    <person id="ped243" depart="729.00">
        <walk from="137" to="171"/>
    </person>
    <person id="ped244" depart="732.00">
        <walk from="190" to="18"/>
    </person>
    <person id="ped245" depart="735.00">
        <walk from="21b" to="-181"/>
    </person>
    <person id="ped246" depart="738.00">
        <walk from="71" to="m91"/>
    </person>
    <person id="ped247" depart="741.00">
        <walk from="20" to="53cd"/>
    </person>
    <person id="ped248" depart="744.00">
        <walk from="9" to="171"/>
    </person>
    <person id="ped249" depart="747.00">
        <walk from="119" to="39"/>
    </person>
    <person id="ped250" depart="750.00">
        <walk from="109[1][0]+20003" to="203[0]"/>
    </person>
    <person id="ped251" depart="753.00">
        <walk from="137" to="74"/>
    </person>
    <person id="ped252" depart="756.00">
        <walk from="201c" to="77[0]"/>
    </person>
    <person id="ped253" depart="759.00">
        <walk from="36" to="57[1]"/>
    </person>
    <person id="ped254" depart="762.00">
        <walk from="56b" to="69"/>
    </person>
    <person id="ped255" depart="765.00">
        <walk from="20002+89[1][0]" to="134"/>
    </person>
    <person id="ped256" depart="768.00">
        <walk from="16" to="72[0]"/>
    </person>
    <person id="ped257" depart="771.00">
        <walk from="119" to="60"/>
    </person>
    <person id="ped258" depart="774.00">
        <walk from="103" to="-18"/>
    </person>
    <person id="ped259" depart="777.00">
        <walk from="66" to="2"/>
    </person>
    <person id="ped260" depart="780.00">
        <walk from="51" to="57[0]"/>
    </person>
    <person id="ped261" depart="783.00">
        <walk from="16" to="12"/>
    </person>
    <person id="ped262" depart="786.00">
        <walk from="109[1][0]+20003" to="187"/>
    </person>
    <person id="ped263" depart="789.00">
        <walk from="62" to="159"/>
    </person>
    <person id="ped264" depart="792.00">
        <walk from="77[0]" to="45"/>
    </person>
    <person id="ped265" depart="795.00">
        <walk from="90" to="179"/>
    </person>
    <person id="ped266" depart="798.00">
        <walk from="93" to="62"/>
    </person>
    <person id="ped267" depart="801.00">
        <walk from="103" to="179"/>
    </person>
    <person id="ped268" depart="804.00">
        <walk from="119" to="19"/>
    </person>
    <person id="ped269" depart="807.00">
        <walk from="77bc" to="189[0]"/>
    </person>
    <person id="ped270" depart="810.00">
        <walk from="-181" to="180"/>
    </person>
    <person id="ped271" depart="813.00">
        <walk from="55" to="186"/>
    </person>
    <person id="ped272" depart="816.00">
        <walk from="m1" to="86"/>
    </person>
    <person id="ped273" depart="819.00">
        <walk from="186" to="121"/>
    </person>
    <person id="ped274" depart="822.00">
        <walk from="159" to="195"/>
    </person>
    <person id="ped275" depart="825.00">
        <walk from="-161" to="120"/>
    </person>
    <person id="ped276" depart="828.00">
        <walk from="200" to="43[1]"/>
    </person>
    <person id="ped277" depart="831.00">
        <walk from="185" to="220b"/>
    </person>
    <person id="ped278" depart="834.00">
        <walk from="-181" to="56a"/>
    </person>
    <person id="ped279" depart="837.00">
        <walk from="33" to="82"/>
    </person>
    <person id="ped280" depart="840.00">
        <walk from="109[0]" to="-122"/>
    </person>
    <person id="ped281" depart="843.00">
        <walk from="186" to="97"/>
    </person>
    <person id="ped282" depart="846.00">
        <walk from="191" to="3"/>
    </person>
    <person id="ped283" depart="849.00">
        <walk from="15" to="220"/>
    </person>
    <person id="ped284" depart="852.00">
        <walk from="60" to="189[0]"/>
    </person>
    <person id="ped285" depart="855.00">
        <walk from="11" to="-69"/>
    </person>
    <person id="ped286" depart="858.00">
        <walk from="127" to="194"/>
    </person>
    <person id="ped287" depart="861.00">
        <walk from="131" to="92"/>
    </person>
    <person id="ped288" depart="864.00">
        <walk from="51" to="60"/>
    </person>
    <person id="ped289" depart="867.00">
        <walk from="51" to="189[0]"/>
    </person>
    <person id="ped290" depart="870.00">
        <walk from="-1b" to="-18"/>
    </person>
    <person id="ped291" depart="873.00">
        <walk from="124" to="1b"/>
    </person>
    <person id="ped292" depart="876.00">
        <walk from="224[1]" to="58[0]"/>
    </person>
    <person id="ped293" depart="879.00">
        <walk from="88" to="77[1][0]"/>
    </person>
    <person id="ped294" depart="882.00">
        <walk from="41" to="53[1][0]"/>
    </person>
    <person id="ped295" depart="885.00">
        <walk from="77[1][0]" to="78[0]"/>
    </person>
    <person id="ped296" depart="888.00">
        <walk from="24" to="32"/>
    </person>
    <person id="ped297" depart="891.00">
        <walk from="92" to="181"/>
    </person>
    <person id="ped298" depart="894.00">
        <walk from="190" to="m91"/>
    </person>
    <person id="ped299" depart="897.00">
        <walk from="220b" to="37"/>
    </person>
    <person id="ped300" depart="900.00">
        <walk from="200" to="-161"/>
    </person>
    <person id="ped301" depart="903.00">
        <walk from="33" to="68"/>
    </person>
    <person id="ped302" depart="906.00">
        <walk from="204a[0]" to="12"/>
    </person>
    <person id="ped303" depart="909.00">
        <walk from="77cd" to="40"/>
    </person>
    <person id="ped304" depart="912.00">
        <walk from="-69" to="28"/>
    </person>
    <person id="ped305" depart="915.00">
        <walk from="13" to="181"/>
    </person>
    <person id="ped306" depart="918.00">
        <walk from="134b" to="222"/>
    </person>
    <person id="ped307" depart="921.00">
        <walk from="189[1][1]" to="113"/>
    </person>
    <person id="ped308" depart="924.00">
        <walk from="69" to="77[1][1]"/>
    </person>
    <person id="ped309" depart="927.00">
        <walk from="28" to="8"/>
    </person>
    <person id="ped310" depart="930.00">
        <walk from="71" to="26"/>
    </person>
    <person id="ped311" depart="933.00">
        <walk from="200" to="115"/>
    </person>
    <person id="ped312" depart="936.00">
        <walk from="77[0]" to="18"/>
    </person>
    <person id="ped313" depart="939.00">
        <walk from="97" to="16"/>
    </person>
    <person id="ped314" depart="942.00">
        <walk from="18" to="42"/>
    </person>
    <person id="ped315" depart="945.00">
        <walk from="53[1][1][0]" to="88"/>
    </person>
    <person id="ped316" depart="948.00">
        <walk from="186" to="118"/>
    </person>
    <person id="ped317" depart="951.00">
        <walk from="72[1]" to="195"/>
    </person>
    <person id="ped318" depart="954.00">
        <walk from="118" to="186"/>
    </person>
    <person id="ped319" depart="957.00">
        <walk from="191" to="1"/>
    </person>
    <person id="ped320" depart="960.00">
        <walk from="30" to="206"/>
    </person>
    <person id="ped321" depart="963.00">
        <walk from="1" to="26"/>
    </person>
    <person id="ped322" depart="966.00">
        <walk from="191" to="71"/>
    </person>
    <person id="ped323" depart="969.00">
        <walk from="13" to="181"/>
    </person>
    <person id="ped324" depart="972.00">
        <walk from="58[1]" to="m90"/>
    </person>
    <person id="ped325" depart="975.00">
        <walk from="24" to="189[1][1]"/>
    </person>
    <person id="ped326" depart="978.00">
        <walk from="53[0]" to="93"/>
    </person>
    <person id="ped327" depart="981.00">
        <walk from="-69" to="137"/>
    </person>
    <person id="ped328" depart="984.00">
        <walk from="77[1][0]" to="190"/>
    </person>
    <person id="ped329" depart="987.00">
        <walk from="77[1][0]" to="39"/>
    </person>
    <person id="ped330" depart="990.00">
        <walk from="109[1][0]+20003" to="53[1][1][0]"/>
    </person>
    <person id="ped331" depart="993.00">
        <walk from="219" to="8"/>
    </person>
    <person id="ped332" depart="996.00">
        <walk from="77[0]" to="17"/>
    </person>
    <person id="ped333" depart="999.00">
        <walk from="59" to="110"/>
    </person>
    <person id="ped334" depart="1002.00">
        <walk from="138" to="204a[0]"/>
    </person>
    <person id="ped335" depart="1005.00">
        <walk from="224[0]" to="181"/>
    </person>
    <person id="ped336" depart="1008.00">
        <walk from="77[1][0]" to="186"/>
    </person>
    <person id="ped337" depart="1011.00">
        <walk from="194" to="60"/>
    </person>
    <person id="ped338" depart="1014.00">
        <walk from="166" to="209"/>
    </person>
    <person id="ped339" depart="1017.00">
        <walk from="77[1][1]" to="39"/>
    </person>
    <person id="ped340" depart="1020.00">
        <walk from="173" to="19"/>
    </person>
    <person id="ped341" depart="1023.00">
        <walk from="56a" to="83"/>
    </person>
    <person id="ped342" depart="1026.00">
        <walk from="188" to="204[1][0]"/>
    </person>
    <person id="ped343" depart="1029.00">
        <walk from="160" to="30"/>
    </person>
    <person id="ped344" depart="1032.00">
        <walk from="8" to="77[1][0]"/>
    </person>
    <person id="ped345" depart="1035.00">
        <walk from="87[1][1]" to="220b"/>
    </person>
    <person id="ped346" depart="1038.00">
        <walk from="116" to="68"/>
    </person>
    <person id="ped347" depart="1041.00">
        <walk from="48" to="53[1][1][0]"/>
    </person>
    <person id="ped348" depart="1044.00">
        <walk from="69" to="171"/>
    </person>
    <person id="ped349" depart="1047.00">
        <walk from="57[0]" to="204b[0]"/>
    </person>
    <person id="ped350" depart="1050.00">
        <walk from="-181" to="56b"/>
    </person>
    <person id="ped351" depart="1053.00">
        <walk from="203[1]" to="121"/>
    </person>
    <person id="ped352" depart="1056.00">
        <walk from="15" to="66"/>
    </person>
    <person id="ped353" depart="1059.00">
        <walk from="200" to="40"/>
    </person>
    <person id="ped354" depart="1062.00">
        <walk from="224[0]" to="21b"/>
    </person>
    <person id="ped355" depart="1065.00">
        <walk from="110" to="220"/>
    </person>
    <person id="ped356" depart="1068.00">
        <walk from="25" to="-181"/>
    </person>
    <person id="ped357" depart="1071.00">
        <walk from="-122" to="97"/>
    </person>
    <person id="ped358" depart="1074.00">
        <walk from="116" to="204a[0]"/>
    </person>
    <person id="ped359" depart="1077.00">
        <walk from="79" to="74"/>
    </person>
    <person id="ped360" depart="1080.00">
        <walk from="21b" to="57[1]"/>
    </person>
    <person id="ped361" depart="1083.00">
        <walk from="50" to="57[0]"/>
    </person>
    <person id="ped362" depart="1086.00">
        <walk from="80" to="1b"/>
    </person>
    <person id="ped363" depart="1089.00">
        <walk from="58[0]" to="75"/>
    </person>
    <person id="ped364" depart="1092.00">
        <walk from="61" to="41"/>
    </person>
    <person id="ped365" depart="1095.00">
        <walk from="37" to="187"/>
    </person>
    <person id="ped366" depart="1098.00">
        <walk from="195" to="16"/>
    </person>
    <person id="ped367" depart="1101.00">
        <walk from="-161" to="109[1][1]"/>
    </person>
    <person id="ped368" depart="1104.00">
        <walk from="11" to="m91"/>
    </person>
    <person id="ped369" depart="1107.00">
        <walk from="24" to="87[1][1]"/>
    </person>
    <person id="ped370" depart="1110.00">
        <walk from="56b" to="103"/>
    </person>
    <person id="ped371" depart="1113.00">
        <walk from="113" to="173"/>
    </person>
    <person id="ped372" depart="1116.00">
        <walk from="122" to="180"/>
    </person>
    <person id="ped373" depart="1119.00">
        <walk from="1b" to="159"/>
    </person>
    <person id="ped374" depart="1122.00">
        <walk from="19" to="20001+87[1][0]"/>
    </person>
    <person id="ped375" depart="1125.00">
        <walk from="65" to="90"/>
    </person>
    <person id="ped376" depart="1128.00">
        <walk from="138" to="50"/>
    </person>
    <person id="ped377" depart="1131.00">
        <walk from="137" to="93"/>
    </person>
    <person id="ped378" depart="1134.00">
        <walk from="77[1][1]" to="49"/>
    </person>
    <person id="ped379" depart="1137.00">
        <walk from="57[1]" to="189[1][1]"/>
    </person>
    <person id="ped380" depart="1140.00">
        <walk from="104" to="45"/>
    </person>
    <person id="ped381" depart="1143.00">
        <walk from="-181" to="84"/>
    </person>
    <person id="ped382" depart="1146.00">
        <walk from="m1" to="69"/>
    </person>
    <person id="ped383" depart="1149.00">
        <walk from="54" to="84"/>
    </person>
    <person id="ped384" depart="1152.00">
        <walk from="53[1][1][0]" to="219"/>
    </person>
    <person id="ped385" depart="1155.00">
        <walk from="188" to="4"/>
    </person>
    <person id="ped386" depart="1158.00">
        <walk from="194" to="127"/>
    </person>
    <person id="ped387" depart="1161.00">
        <walk from="212" to="30"/>
    </person>
    <person id="ped388" depart="1164.00">
        <walk from="50" to="53[1][0]"/>
    </person>
    <person id="ped389" depart="1167.00">
        <walk from="189[0]" to="218"/>
    </person>
    <person id="ped390" depart="1170.00">
        <walk from="58[0]" to="87[0]"/>
    </person>
    <person id="ped391" depart="1173.00">
        <walk from="-181" to="209"/>
    </person>
    <person id="ped392" depart="1176.00">
        <walk from="21b" to="28"/>
    </person>
    <person id="ped393" depart="1179.00">
        <walk from="189[0]" to="67"/>
    </person>
    <person id="ped394" depart="1182.00">
        <walk from="194" to="80"/>
    </person>
    <person id="ped395" depart="1185.00">
        <walk from="9" to="56a"/>
    </person>
    <person id="ped396" depart="1188.00">
        <walk from="117" to="72[0]"/>
    </person>
    <person id="ped397" depart="1191.00">
        <walk from="77bc" to="10"/>
    </person>
    <person id="ped398" depart="1194.00">
        <walk from="57[0]" to="59"/>
    </person>
    <person id="ped399" depart="1197.00">
        <walk from="195" to="18"/>
    </person>
    <person id="ped400" depart="1200.00">
        <walk from="-18" to="84"/>
    </person>
    <person id="ped401" depart="1203.00">
        <walk from="134b" to="61"/>
    </person>
    <person id="ped402" depart="1206.00">
        <walk from="17" to="20001+87[1][0]"/>
    </person>
    <person id="ped403" depart="1209.00">
        <walk from="43[0]" to="131"/>
    </person>
    <person id="ped404" depart="1212.00">
        <walk from="57[1]" to="22"/>
    </person>
    <person id="ped405" depart="1215.00">
        <walk from="71" to="14"/>
    </person>
    <person id="ped406" depart="1218.00">
        <walk from="m90" to="113"/>
    </person>
    <person id="ped407" depart="1221.00">
        <walk from="-1b" to="92"/>
    </person>
    <person id="ped408" depart="1224.00">
        <walk from="190" to="220"/>
    </person>
    <person id="ped409" depart="1227.00">
        <walk from="201" to="153"/>
    </person>
    <person id="ped410" depart="1230.00">
        <walk from="21b" to="30"/>
    </person>
    <person id="ped411" depart="1233.00">
        <walk from="20002+89[1][0]" to="58[1]"/>
    </person>
    <person id="ped412" depart="1236.00">
        <walk from="39" to="210"/>
    </person>
    <person id="ped413" depart="1239.00">
        <walk from="48" to="189[0]"/>
    </person>
    <person id="ped414" depart="1242.00">
        <walk from="57[0]" to="33"/>
    </person>
    <person id="ped415" depart="1245.00">
        <walk from="113" to="124"/>
    </person>
    <person id="ped416" depart="1248.00">
        <walk from="109[1][0]+20003" to="4c"/>
    </person>
    <person id="ped417" depart="1251.00">
        <walk from="171" to="71"/>
    </person>
    <person id="ped418" depart="1254.00">
        <walk from="89[0]" to="224[1]"/>
    </person>
    <person id="ped419" depart="1257.00">
        <walk from="2" to="180"/>
    </person>
    <person id="ped420" depart="1260.00">
        <walk from="20" to="36"/>
    </person>
    <person id="ped421" depart="1263.00">
        <walk from="19" to="15"/>
    </person>
    <person id="ped422" depart="1266.00">
        <walk from="204[1][1]" to="136"/>
    </person>
    <person id="ped423" depart="1269.00">
        <walk from="11" to="48"/>
    </person>
    <person id="ped424" depart="1272.00">
        <walk from="56a" to="135"/>
    </person>
    <person id="ped425" depart="1275.00">
        <walk from="41" to="51"/>
    </person>
    <person id="ped426" depart="1278.00">
        <walk from="180" to="58[1]"/>
    </person>
    <person id="ped427" depart="1281.00">
        <walk from="104" to="138"/>
    </person>
    <person id="ped428" depart="1284.00">
        <walk from="189[0]" to="185"/>
    </person>
    <person id="ped429" depart="1287.00">
        <walk from="77bc" to="20"/>
    </person>
    <person id="ped430" depart="1290.00">
        <walk from="34" to="136"/>
    </person>
    <person id="ped431" depart="1293.00">
        <walk from="59" to="30"/>
    </person>
    <person id="ped432" depart="1296.00">
        <walk from="220" to="33"/>
    </person>
    <person id="ped433" depart="1299.00">
        <walk from="209" to="31"/>
    </person>
    <person id="ped434" depart="1302.00">
        <walk from="122" to="53[0]"/>
    </person>
    <person id="ped435" depart="1305.00">
        <walk from="109[1][0]+20003" to="166"/>
    </person>
    <person id="ped436" depart="1308.00">
        <walk from="203[0]" to="115"/>
    </person>
    <person id="ped437" depart="1311.00">
        <walk from="179" to="201"/>
    </person>
    <person id="ped438" depart="1314.00">
        <walk from="53[0]" to="200"/>
    </person>
    <person id="ped439" depart="1317.00">
        <walk from="71" to="35"/>
    </person>
    <person id="ped440" depart="1320.00">
        <walk from="58[0]" to="220b"/>
    </person>
    <person id="ped441" depart="1323.00">
        <walk from="195" to="67"/>
    </person>
    <person id="ped442" depart="1326.00">
        <walk from="80" to="135"/>
    </person>
    <person id="ped443" depart="1329.00">
        <walk from="103" to="88"/>
    </person>
    <person id="ped444" depart="1332.00">
        <walk from="21b" to="33"/>
    </person>
    <person id="ped445" depart="1335.00">
        <walk from="224[1]" to="46"/>
    </person>
    <person id="ped446" depart="1338.00">
        <walk from="45" to="49"/>
    </person>
    <person id="ped447" depart="1341.00">
        <walk from="80" to="24"/>
    </person>
    <person id="ped448" depart="1344.00">
        <walk from="78[1][1]" to="120"/>
    </person>
    <person id="ped449" depart="1347.00">
        <walk from="30" to="200"/>
    </person>
    <person id="ped450" depart="1350.00">
        <walk from="131" to="m90"/>
    </person>
    <person id="ped451" depart="1353.00">
        <walk from="133" to="-181"/>
    </person>
    <person id="ped452" depart="1356.00">
        <walk from="116" to="65"/>
    </person>
    <person id="ped453" depart="1359.00">
        <walk from="134b" to="159"/>
    </person>
    <person id="ped454" depart="1362.00">
        <walk from="57[0]" to="204a[0]"/>
    </person>
    <person id="ped455" depart="1365.00">
        <walk from="194" to="57[0]"/>
    </person>
    <person id="ped456" depart="1368.00">
        <walk from="2" to="89[1][1]"/>
    </person>
    <person id="ped457" depart="1371.00">
        <walk from="12" to="38"/>
    </person>
    <person id="ped458" depart="1374.00">
        <walk from="203[1]b" to="186"/>
    </person>
    <person id="ped459" depart="1377.00">
        <walk from="-18" to="15"/>
    </person>
    <person id="ped460" depart="1380.00">
        <walk from="206" to="53[1][0]"/>
    </person>
    <person id="ped461" depart="1383.00">
        <walk from="224[1]" to="20"/>
    </person>
    <person id="ped462" depart="1386.00">
        <walk from="203[1]" to="173"/>
    </person>
    <person id="ped463" depart="1389.00">
        <walk from="204a[0]" to="-161"/>
    </person>
    <person id="ped464" depart="1392.00">
        <walk from="53[0]" to="38"/>
    </person>
    <person id="ped465" depart="1395.00">
        <walk from="49" to="84"/>
    </person>
    <person id="ped466" depart="1398.00">
        <walk from="50" to="159"/>
    </person>
    <person id="ped467" depart="1401.00">
        <walk from="50" to="57[1]"/>
    </person>
    <person id="ped468" depart="1404.00">
        <walk from="202" to="77[0]"/>
    </person>
    <person id="ped469" depart="1407.00">
        <walk from="53cd" to="60"/>
    </person>
    <person id="ped470" depart="1410.00">
        <walk from="93" to="212"/>
    </person>
    <person id="ped471" depart="1413.00">
        <walk from="109[1][1]" to="202"/>
    </person>
    <person id="ped472" depart="1416.00">
        <walk from="212" to="72[1]"/>
    </person>
    <person id="ped473" depart="1419.00">
        <walk from="117" to="181"/>
    </person>
    <person id="ped474" depart="1422.00">
        <walk from="28" to="210"/>
    </person>
    <person id="ped475" depart="1425.00">
        <walk from="62" to="79"/>
    </person>
    <person id="ped476" depart="1428.00">
        <walk from="211" to="186"/>
    </person>
    <person id="ped477" depart="1431.00">
        <walk from="191" to="80"/>
    </person>
    <person id="ped478" depart="1434.00">
        <walk from="136" to="186"/>
    </person>
    <person id="ped479" depart="1437.00">
        <walk from="39" to="75"/>
    </person>
    <person id="ped480" depart="1440.00">
        <walk from="13" to="42"/>
    </person>
    <person id="ped481" depart="1443.00">
        <walk from="-69" to="131"/>
    </person>
    <person id="ped482" depart="1446.00">
        <walk from="34" to="1b"/>
    </person>
    <person id="ped483" depart="1449.00">
        <walk from="74" to="19"/>
    </person>
    <person id="ped484" depart="1452.00">
        <walk from="88" to="165"/>
    </person>
    <person id="ped485" depart="1455.00">
        <walk from="203[1]" to="65"/>
    </person>
    <person id="ped486" depart="1458.00">
        <walk from="77cd" to="181"/>
    </person>
    <person id="ped487" depart="1461.00">
        <walk from="53[1][0]" to="20"/>
    </person>
    <person id="ped488" depart="1464.00">
        <walk from="186" to="31"/>
    </person>
    <person id="ped489" depart="1467.00">
        <walk from="179" to="206"/>
    </person>
    <person id="ped490" depart="1470.00">
        <walk from="179" to="68"/>
    </person>
    <person id="ped491" depart="1473.00">
        <walk from="14" to="26"/>
    </person>
    <person id="ped492" depart="1476.00">
        <walk from="3" to="53[1][1][0]"/>
    </person>
    <person id="ped493" depart="1479.00">
        <walk from="77ab" to="89[0]"/>
    </person>
    <person id="ped494" depart="1482.00">
        <walk from="75" to="119"/>
    </person>
    <person id="ped495" depart="1485.00">
        <walk from="35" to="28"/>
    </person>
    <person id="ped496" depart="1488.00">
        <walk from="201" to="203[0]"/>
    </person>
    <person id="ped497" depart="1491.00">
        <walk from="201" to="43[0]"/>
    </person>
    <person id="ped498" depart="1494.00">
        <walk from="28" to="71"/>
    </person>
    <person id="ped499" depart="1497.00">
        <walk from="78[1][1]" to="18"/>
    </person>
    <person id="ped500" depart="1500.00">
        <walk from="78[0]" to="13"/>
    </person>
    <person id="ped501" depart="1503.00">
        <walk from="212" to="77bc"/>
    </person>
    <person id="ped502" depart="1506.00">
        <walk from="71" to="195"/>
    </person>
    <person id="ped503" depart="1509.00">
        <walk from="119" to="181"/>
    </person>
    <person id="ped504" depart="1512.00">
        <walk from="137" to="85"/>
    </person>
    <person id="ped505" depart="1515.00">
        <walk from="153" to="78[0]"/>
    </person>
    <person id="ped506" depart="1518.00">
        <walk from="18" to="72[0]"/>
    </person>
    <person id="ped507" depart="1521.00">
        <walk from="212" to="219"/>
    </person>
    <person id="ped508" depart="1524.00">
        <walk from="119" to="43[0]"/>
    </person>
    <person id="ped509" depart="1527.00">
        <walk from="92" to="210"/>
    </person>
    <person id="ped510" depart="1530.00">
        <walk from="24" to="62"/>
    </person>
    <person id="ped511" depart="1533.00">
        <walk from="201" to="87[1][1]"/>
    </person>
    <person id="ped512" depart="1536.00">
        <walk from="186" to="11"/>
    </person>
    <person id="ped513" depart="1539.00">
        <walk from="97" to="58[0]"/>
    </person>
    <person id="ped514" depart="1542.00">
        <walk from="84" to="190"/>
    </person>
    <person id="ped515" depart="1545.00">
        <walk from="m90" to="77[1][0]"/>
    </person>
    <person id="ped516" depart="1548.00">
        <walk from="166" to="87[0]"/>
    </person>
    <person id="ped517" depart="1551.00">
        <walk from="77[1][1]" to="67"/>
    </person>
    <person id="ped518" depart="1554.00">
        <walk from="42" to="12"/>
    </person>
    <person id="ped519" depart="1557.00">
        <walk from="86" to="m90"/>
    </person>
    <person id="ped520" depart="1560.00">
        <walk from="19" to="66"/>
    </person>
    <person id="ped521" depart="1563.00">
        <walk from="18" to="59"/>
    </person>
    <person id="ped522" depart="1566.00">
        <walk from="26" to="m91"/>
    </person>
    <person id="ped523" depart="1569.00">
        <walk from="36" to="212"/>
    </person>
    <person id="ped524" depart="1572.00">
        <walk from="131" to="210"/>
    </person>
    <person id="ped525" depart="1575.00">
        <walk from="89[1][1]" to="31"/>
    </person>
    <person id="ped526" depart="1578.00">
        <walk from="24" to="m1"/>
    </person>
    <person id="ped527" depart="1581.00">
        <walk from="56a" to="72[1]"/>
    </person>
    <person id="ped528" depart="1584.00">
        <walk from="69" to="87[1][1]"/>
    </person>
    <person id="ped529" depart="1587.00">
        <walk from="191" to="224[1]"/>
    </person>
    <person id="ped530" depart="1590.00">
        <walk from="20001+87[1][0]" to="-18"/>
    </person>
    <person id="ped531" depart="1593.00">
        <walk from="55" to="89[0]"/>
    </person>
    <person id="ped532" depart="1596.00">
        <walk from="179" to="86"/>
    </person>
    <person id="ped533" depart="1599.00">
        <walk from="90" to="181"/>
    </person>
    <person id="ped534" depart="1602.00">
        <walk from="189[1][1]" to="78[1][1]"/>
    </person>
    <person id="ped535" depart="1605.00">
        <walk from="93" to="16"/>
    </person>
    <person id="ped536" depart="1608.00">
        <walk from="-122" to="109[1][1]"/>
    </person>
    <person id="ped537" depart="1611.00">
        <walk from="77bc" to="36"/>
    </person>
    <person id="ped538" depart="1614.00">
        <walk from="1b" to="86"/>
    </person>
    <person id="ped539" depart="1617.00">
        <walk from="220" to="68"/>
    </person>
    <person id="ped540" depart="1620.00">
        <walk from="20" to="78[1][1]"/>
    </person>
    <person id="ped541" depart="1623.00">
        <walk from="33" to="82"/>
    </person>
    <person id="ped542" depart="1626.00">
        <walk from="-181" to="72[0]"/>
    </person>
    <person id="ped543" depart="1629.00">
        <walk from="124" to="190"/>
    </person>
    <person id="ped544" depart="1632.00">
        <walk from="86" to="201c"/>
    </person>
    <person id="ped545" depart="1635.00">
        <walk from="40" to="4c"/>
    </person>
    <person id="ped546" depart="1638.00">
        <walk from="138" to="20002+89[1][0]"/>
    </person>
    <person id="ped547" depart="1641.00">
        <walk from="136" to="103"/>
    </person>
    <person id="ped548" depart="1644.00">
        <walk from="77[1][0]" to="49"/>
    </person>
    <person id="ped549" depart="1647.00">
        <walk from="161" to="204[1][1]"/>
    </person>
    <person id="ped550" depart="1650.00">
        <walk from="127" to="78[0]"/>
    </person>
    <person id="ped551" depart="1653.00">
        <walk from="136" to="16"/>
    </person>
    <person id="ped552" depart="1656.00">
        <walk from="224[1]" to="80"/>
    </person>
    <person id="ped553" depart="1659.00">
        <walk from="131" to="36"/>
    </person>
    <person id="ped554" depart="1662.00">
        <walk from="210" to="159"/>
    </person>
    <person id="ped555" depart="1665.00">
        <walk from="90" to="171"/>
    </person>
    <person id="ped556" depart="1668.00">
        <walk from="77ab" to="28"/>
    </person>
    <person id="ped557" depart="1671.00">
        <walk from="19" to="72[0]"/>
    </person>
    <person id="ped558" depart="1674.00">
        <walk from="153" to="201c"/>
    </person>
    <person id="ped559" depart="1677.00">
        <walk from="31" to="43[0]"/>
    </person>
    <person id="ped560" depart="1680.00">
        <walk from="189[0]" to="20001+87[1][0]"/>
    </person>
    <person id="ped561" depart="1683.00">
        <walk from="56a" to="153"/>
    </person>
    <person id="ped562" depart="1686.00">
        <walk from="122" to="83"/>
    </person>
    <person id="ped563" depart="1689.00">
        <walk from="166" to="131"/>
    </person>
    <person id="ped564" depart="1692.00">
        <walk from="222" to="72[0]"/>
    </person>
    <person id="ped565" depart="1695.00">
        <walk from="53[1][1][0]" to="137"/>
    </person>
    <person id="ped566" depart="1698.00">
        <walk from="209" to="119"/>
    </person>
    <person id="ped567" depart="1701.00">
        <walk from="19" to="57[1]"/>
    </person>
    <person id="ped568" depart="1704.00">
        <walk from="72[0]" to="218"/>
    </person>
    <person id="ped569" depart="1707.00">
        <walk from="131" to="88"/>
    </person>
    <person id="ped570" depart="1710.00">
        <walk from="173" to="53[0]"/>
    </person>
    <person id="ped571" depart="1713.00">
        <walk from="185" to="194"/>
    </person>
    <person id="ped572" depart="1716.00">
        <walk from="90" to="15"/>
    </person>
    <person id="ped573" depart="1719.00">
        <walk from="220b" to="202"/>
    </person>
    <person id="ped574" depart="1722.00">
        <walk from="-161" to="92"/>
    </person>
    <person id="ped575" depart="1725.00">
        <walk from="35" to="-161"/>
    </person>
    <person id="ped576" depart="1728.00">
        <walk from="197" to="160"/>
    </person>
    <person id="ped577" depart="1731.00">
        <walk from="131" to="134b"/>
    </person>
    <person id="ped578" depart="1734.00">
        <walk from="m2" to="57[1]"/>
    </person>
    <person id="ped579" depart="1737.00">
        <walk from="89[0]" to="127"/>
    </person>
    <person id="ped580" depart="1740.00">
        <walk from="20001+87[1][0]" to="133"/>
    </person>
    <person id="ped581" depart="1743.00">
        <walk from="21b" to="200"/>
    </person>
    <person id="ped582" depart="1746.00">
        <walk from="131" to="36"/>
    </person>
    <person id="ped583" depart="1749.00">
        <walk from="115" to="190"/>
    </person>
    <person id="ped584" depart="1752.00">
        <walk from="84" to="74"/>
    </person>
    <person id="ped585" depart="1755.00">
        <walk from="54" to="58[0]"/>
    </person>
    <person id="ped586" depart="1758.00">
        <walk from="110" to="65"/>
    </person>
    <person id="ped587" depart="1761.00">
        <walk from="32" to="50"/>
    </person>
    <person id="ped588" depart="1764.00">
        <walk from="58[0]" to="49"/>
    </person>
    <person id="ped589" depart="1767.00">
        <walk from="84" to="14"/>
    </person>
    <person id="ped590" depart="1770.00">
        <walk from="173" to="44"/>
    </person>
    <person id="ped591" depart="1773.00">
        <walk from="33" to="35"/>
    </person>
    <person id="ped592" depart="1776.00">
        <walk from="185" to="110"/>
    </person>
    <person id="ped593" depart="1779.00">
        <walk from="160" to="89[0]"/>
    </person>
    <person id="ped594" depart="1782.00">
        <walk from="42" to="56a"/>
    </person>
    <person id="ped595" depart="1785.00">
        <walk from="50" to="188"/>
    </person>
    <person id="ped596" depart="1788.00">
        <walk from="39" to="201c"/>
    </person>
    <person id="ped597" depart="1791.00">
        <walk from="189[1][1]" to="m90"/>
    </person>
    <person id="ped598" depart="1794.00">
        <walk from="220" to="26"/>
    </person>
    <person id="ped599" depart="1797.00">
        <walk from="11" to="161"/>
    </person>
</routes>
