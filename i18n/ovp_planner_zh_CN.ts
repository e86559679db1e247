<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>BaselineAlgorithm</name>
    <message>
        <location filename="../processing/algorithms/baseline.py" line="42"/>
        <source>Oblique grid baseline</source>
        <translation>倾斜网格基线</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/baseline.py" line="45"/>
        <source>Evaluation</source>
        <translation>评估</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/baseline.py" line="55"/>
        <source>Plans the usual oblique photogrammetry flight at the same GSD as the optimised plan, to compare OVP against it (the command line&apos;s ovp baseline): a fixed-height lawn-mower grid with a nadir and four 45 degree oblique images per station.

Camera: a five-lens camera (PSDK102S, IXM-RS150F) takes the nadir and the four obliques at each trigger, in one pass (PATTERN penta); a single camera (P1, FC6310R, M3E and the other DJI presets; empty CAMERA: the DRONE&apos;s own camera, else the P1) flies five passes over the same stations, nadir, then the gimbal at -45 degrees looking along the line heading, +90, +180 and +270 degrees (PATTERN single). The lines are the nadir footprint&apos;s width x (1 - side overlap) apart and the photos its length x (1 - forward overlap), OVERLAP F,S in percent (80,70; the paper&apos;s flights used 85,85), along LINE_HEADING (empty: the site&apos;s longest side), over the site grown by BUFFER (empty: the height x tan 45 degrees). The height is the nadir distance of the GSD above the ground, raised to clear the safe-flying zone (MARGIN, MIN_AGL), up to MAX_AGL.

Then the zones, flights in line order, the safety audit and the mission files as in Plan flights and export missions (DRONES, DRONE, TAKEOFF, FORMATS, ...; SHOT_TIME defaults to 0: photos on the move), and the photos&apos; levels on the evaluation points of Plan optimised views with the same TH, DMAX, SEED and spacing, so both compare.

Outputs: Zones, Sub-zones, Flights, Waypoints, the photos (VIEWS), MISSIONS, a JSON REPORT (levels overall and by surface, counts, zones, safety, the grid), PHOTO_COUNT, LEVEL_I_PERCENT, FACADE_LEVEL_I_PERCENT, FLIGHT_COUNT and FILE_COUNT. An unsafe flight or a cancelled run writes nothing.</source>
        <translation>按与优化方案相同的 GSD 规划常规的倾斜摄影航线，用来与 OVP 对比（即命令行的 ovp baseline）：固定高度的往返式网格，每个站点一张垂直影像和四张 45 度倾斜影像。

相机：五镜头相机（PSDK102S、IXM-RS150F）每次触发同时拍摄垂直影像和四张倾斜影像，一遍飞完（PATTERN penta）；单相机（P1、FC6310R、M3E 及其他大疆预设；CAMERA 留空：DRONE 自带的相机，否则为 P1）在相同站点上飞五遍：先垂直拍摄，再将云台置于 -45 度，依次朝航线方向、+90、+180 和 +270 度拍摄（PATTERN single）。航线间距为垂直影像覆盖宽度 x（1 - 旁向重叠度），拍照间距为其覆盖长度 x（1 - 航向重叠度），OVERLAP F,S 以百分比给出（80,70；论文中的飞行用 85,85）；航线方向为 LINE_HEADING（留空：沿场地最长边），覆盖范围为场地外扩 BUFFER（留空：飞行高度 x tan 45 度）。飞行高度为该 GSD 下垂直相机离地面的距离，必要时抬高以越过安全飞行区（MARGIN、MIN_AGL），最高为 MAX_AGL。

随后与“规划航线并导出任务”相同：分区、按航线顺序飞行的航线、安全审核和任务文件（DRONES、DRONE、TAKEOFF、FORMATS 等；SHOT_TIME 默认为 0：飞行中拍照）；并在与“规划优化视角”相同的评估点上（相同的 TH、DMAX、SEED 和间距）计算照片达到的等级，使两者可以对比。

输出：分区、子分区、航线、航点、照片（VIEWS）、任务文件夹 MISSIONS、JSON 报告 REPORT（总体及按表面类型的等级、数量、分区、安全审核、网格）、PHOTO_COUNT、LEVEL_I_PERCENT、FACADE_LEVEL_I_PERCENT、FLIGHT_COUNT 和 FILE_COUNT。航线不安全或运行被取消时不写出任何内容。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/baseline.py" line="89"/>
        <source>Grid photos</source>
        <translation>网格照片</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/baseline.py" line="92"/>
        <source>Photos</source>
        <translation>照片</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/baseline.py" line="93"/>
        <source>Evaluation points at level I (%)</source>
        <translation>I 级评估点（%）</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/baseline.py" line="94"/>
        <source>Facade points at level I (%)</source>
        <translation>I 级立面点（%）</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/baseline.py" line="98"/>
        <source>Cancelled: no outputs were written.</source>
        <translation>已取消：未写入任何输出。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/baseline.py" line="125"/>
        <source>{0} grid, {1}: {2} lines x {3} pass(es), {4} stations, {5} photos, {6} % of the evaluation points at level I.</source>
        <translation>{0} 网格，{1}：{2} 条航线 x {3} 遍，{4} 个站点，{5} 张照片，{6} % 的评估点达到 I 级。</translation>
    </message>
</context>
<context>
    <name>CompareAlgorithm</name>
    <message>
        <location filename="../processing/algorithms/compare.py" line="37"/>
        <source>Compare plans (HTML report)</source>
        <translation>比较方案（HTML 报告）</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/compare.py" line="40"/>
        <source>Evaluation</source>
        <translation>评估</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/compare.py" line="50"/>
        <source>Compares two or more plans in one report that opens offline in a browser: the reconstructability levels I-VI (the paper&apos;s Table 2) side by side, overall and by roof, facade, ground and elevated object, recomputed from each plan&apos;s h at one reference TH (empty: the first plan&apos;s); level maps of the evaluation points and facade elevations of the weakest buildings; the zone and flight map; the statistics per zone (Table 7); histograms of h; and level I against the photo count.

PLANS: the report.json of each plan&apos;s output folder (from ovp plan, ovp baseline, ovp evaluate or ovp demo: the folder also holds site.gpkg). NAMES: one label per plan, comma-separated (KIND:LABEL groups plans into one line of the trade-off curve).

OUTPUT: the folder of report.html and its figures (replaced when it exists).</source>
        <translation>在一份可离线用浏览器打开的报告中比较两个或更多方案：并列给出可重建性等级 I-VI（论文表 2），包括总体以及按屋顶、立面、地面和高出地面的物体分类的结果，均按同一个参考 TH（留空：取第一个方案的 TH）由各方案的 h 重新计算；评估点的等级分布图以及最薄弱建筑的立面展开图；分区与航线图；各分区统计（表 7）；h 的直方图；以及 I 级比例与照片数量的关系。

PLANS：每个方案输出文件夹中的 report.json（来自 ovp plan、ovp baseline、ovp evaluate 或 ovp demo；该文件夹中还须有 site.gpkg）。NAMES：每个方案一个标签，以逗号分隔（KIND:LABEL 将方案归入权衡曲线中的同一条线）。

OUTPUT：存放 report.html 及其图件的文件夹（已存在时将被替换）。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/compare.py" line="64"/>
        <source>Plans (report.json of each output folder)</source>
        <translation>方案（各输出文件夹中的 report.json）</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/compare.py" line="66"/>
        <source>Labels (comma-separated)</source>
        <translation>标签（逗号分隔）</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/compare.py" line="69"/>
        <source>Report folder</source>
        <translation>报告文件夹</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/compare.py" line="70"/>
        <source>Comparison report</source>
        <translation>比较报告</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/compare.py" line="73"/>
        <source>Cancelled: no report was written.</source>
        <translation>已取消：未写出报告。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/compare.py" line="99"/>
        <source>Report: {0}</source>
        <translation>报告：{0}</translation>
    </message>
</context>
<context>
    <name>DependencyMessage</name>
    <message>
        <location filename="../ovp_plugin/deps.py" line="126"/>
        <source>Python packages missing in QGIS&apos;s Python, the OVP Planner algorithms are not loaded: {0}.</source>
        <translation>QGIS 的 Python 中缺少 Python 包，OVP Planner 算法未加载：{0}。</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="130"/>
        <source>optional: {0}</source>
        <translation>可选：{0}</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="132"/>
        <source>Optional Python packages are not installed (OVP Planner works, slower or without some inputs): {0}.</source>
        <translation>未安装可选的 Python 包（OVP Planner 可以运行，但较慢或不支持部分输入）：{0}。</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="136"/>
        <source>Install them with: {0}</source>
        <translation>安装命令：{0}</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="156"/>
        <source>Install</source>
        <translation>安装</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="161"/>
        <source>Details</source>
        <translation>详情</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="185"/>
        <source>OVP Planner needs these Python packages in QGIS&apos;s own Python:</source>
        <translation>OVP Planner 需要在 QGIS 自带的 Python 中安装以下 Python 包：</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="187"/>
        <source>required</source>
        <translation>必需</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="187"/>
        <source>optional</source>
        <translation>可选</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="190"/>
        <source>Install them into your user site-packages, then restart QGIS:</source>
        <translation>将它们安装到用户 site-packages 中，然后重启 QGIS：</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="194"/>
        <source>Problems without a pip line need a package built for this QGIS (e.g. from your distribution).</source>
        <translation>没有 pip 命令的问题需要为此 QGIS 构建的软件包（例如来自您的发行版）。</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="197"/>
        <source>pip output:</source>
        <translation>pip 输出：</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="206"/>
        <source>Python dependencies of OVP Planner</source>
        <translation>OVP Planner 的 Python 依赖</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="220"/>
        <source>Installing…</source>
        <translation>正在安装…</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="231"/>
        <source>The Python packages are installed ({0}). Restart QGIS to load OVP Planner&apos;s algorithms.</source>
        <translation>Python 包已安装（{0}）。请重启 QGIS 以加载 OVP Planner 的算法。</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/deps.py" line="236"/>
        <source>pip failed: {0}. Run this command yourself: {1}</source>
        <translation>pip 失败：{0}。请自行运行此命令：{1}</translation>
    </message>
</context>
<context>
    <name>EvaluateAlgorithm</name>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="61"/>
        <source>Evaluate missions or views</source>
        <translation>评估任务或视点</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="64"/>
        <source>Evaluation</source>
        <translation>评估</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="107"/>
        <source>Mission file</source>
        <translation>任务文件</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="107"/>
        <source>Mission files (*.kmz *.kml *.plan *.waypoints *.txt)</source>
        <translation>任务文件 (*.kmz *.kml *.plan *.waypoints *.txt)</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="110"/>
        <source>Folder of mission files</source>
        <translation>任务文件所在文件夹</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="114"/>
        <source>Views layer (instead of missions)</source>
        <translation>视点图层（代替任务）</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="121"/>
        <source>Evaluation points</source>
        <translation>评估点</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="121"/>
        <source>Coverage holes</source>
        <translation>覆盖漏洞</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="132"/>
        <source>Photos</source>
        <translation>照片</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="121"/>
        <source>Flights</source>
        <translation>航线</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="129"/>
        <source>Report</source>
        <translation>报告</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="129"/>
        <source>JSON files (*.json)</source>
        <translation>JSON 文件 (*.json)</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="133"/>
        <source>Evaluation points at level I (%)</source>
        <translation>I 级评估点（%）</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="134"/>
        <source>Facade points at level I (%)</source>
        <translation>I 级立面点（%）</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="135"/>
        <source>Safety audit passed</source>
        <translation>安全审核通过</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="139"/>
        <source>Cancelled: no outputs were written.</source>
        <translation>已取消：未写出任何输出。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="182"/>
        <source>The missions&apos; DJI payload is {0}; CAMERA is not used.</source>
        <translation>任务的 DJI 负载为 {0}；不使用 CAMERA。</translation>
    </message>
    <message>
        <location filename="../processing/score_outputs.py" line="26"/>
        <source>{0} photos ({1}) on {2} evaluation points (level I: h &gt;= {3}):</source>
        <translation>{0} 张照片（{1}），{2} 个评估点（I 级：h &gt;= {3}）：</translation>
    </message>
    <message>
        <location filename="../processing/score_outputs.py" line="34"/>
        <source>Unsafe: {0}</source>
        <translation>不安全：{0}</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="75"/>
        <source>Scores the photos of any mission, ours or another tool&apos;s, against the site&apos;s rough model, and checks the mission&apos;s safety before it is flown.

Poses: a MISSION file (DJI WPML .kmz, also with waylines.wpml only; QGroundControl .plan, including survey items; QGC WPL 110 .waypoints; KML), a MISSION_FOLDER (such as the missions folder Export missions wrote: each flight read once), a PHOTO_FOLDER of JPEGs (the EXIF GPS position and camera, DJI&apos;s XMP gimbal pitch and yaw and its absolute or relative altitude; each subfolder one flight), or a POSES layer of views (PointZ with heading_deg and pitch_deg, as Plan optimised views writes). Photos come from each format&apos;s own rules: gimbal pitch and heading as the format applies them, single photos and interval captures along the legs. The camera is the mission&apos;s DJI payload where the file names one, the photos&apos; EXIF camera (a preset when the model, lens and image size match one), else CAMERA; a five-lens camera (PSDK102S, IXM-RS150F) takes five images per photo, nadir and four 45 degree obliques.

Site inputs: as in Rough model and safe-flying zone. GSD or DISTANCE sets the viewing distance, DMAX the farthest distance that counts (empty: twice it), TH the reconstructability of level I; with the same SEED and evaluation point spacing the evaluation points are those of Plan optimised views, so both compare.

Outputs: Evaluation points (h, level I-VI, surface), Holes (groups of points below level I: roof and ground polygons, facade strips along the footprint edge, with their heights), Photos, Flights (the missions&apos; paths) and a JSON REPORT (level tables overall and by roof, facade, ground and elevated object, photos, path length, flight time, the safety audit). The audit samples every leg every 0.5 m against the obstacle model and checks the home height against the site&apos;s ground (HOME_TOLERANCE), the home on open ground and the waypoints inside the data; an unsafe mission is reported (AUDIT_OK false, a warning per problem), not refused. A mission far from the site, an unknown file, malformed or unsafe XML (DTDs and entities are refused) or a KMZ over 100 MB stop with an error and write nothing.</source>
        <translation>用场地的粗略模型为任意任务（本工具或其他工具生成的）的照片评分，并在飞行前检查任务的安全性。

位姿：一个 MISSION 任务文件（DJI WPML .kmz，也可只含 waylines.wpml；QGroundControl .plan，包括测绘项；QGC WPL 110 .waypoints；KML），一个 MISSION_FOLDER（例如“导出任务”写出的任务文件夹：每个航次只读取一次），一个 JPEG 照片文件夹 PHOTO_FOLDER（EXIF 的 GPS 位置和相机，DJI XMP 的云台俯仰、偏航及其绝对或相对高度；每个子文件夹为一个航次），或一个视点图层 POSES（带 heading_deg 和 pitch_deg 的 PointZ，与“规划优化视点”的输出相同）。照片按各格式自身的规则得出：云台俯仰和航向按格式的规定生效，包括单张拍照和沿航段的间隔拍照。相机取文件中注明的 DJI 负载，或照片 EXIF 中的相机（型号、镜头和影像尺寸与某个预设一致时取该预设），否则取 CAMERA；五镜头相机（PSDK102S、IXM-RS150F）每次拍照得到五张影像：一张垂直和四张 45 度倾斜影像。

场地输入：与“粗略模型和安全飞行区”相同。GSD 或 DISTANCE 决定观测距离，DMAX 为计入的最远距离（留空：其两倍），TH 为 I 级所需的可重建性；使用相同的 SEED 和评估点间距时，评估点与“规划优化视点”的相同，两者可以直接比较。

输出：评估点（h、等级 I-VI、表面类型）、覆盖漏洞（低于 I 级的点群：屋顶和地面为多边形，立面为沿轮廓边的条带，并带高度）、照片、航线（任务的路径）以及 JSON 报告 REPORT（总体及按屋顶、立面、地面和高出地面物体分类的等级表、照片数、路径长度、飞行时间、安全审核）。审核以 0.5 m 间隔对每条航段采样并与障碍物模型比较，检查起飞点高度与场地地面的差（HOME_TOLERANCE）、起飞点是否在空旷地面上以及航点是否在数据范围内；不安全的任务会被报告（AUDIT_OK 为 false，每个问题一条警告），而不会被拒绝。远离场地的任务、未知文件、格式错误或不安全的 XML（拒绝 DTD 和实体）或超过 100 MB 的 KMZ 会报错停止，且不写出任何内容。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/evaluate.py" line="184"/>
        <source>The photos&apos; EXIF camera is {0}; CAMERA is not used.</source>
        <translation>照片 EXIF 中的相机为 {0}；不使用 CAMERA。</translation>
    </message>
</context>
<context>
    <name>ExportMissionsAlgorithm</name>
    <message>
        <location filename="../processing/algorithms/exportmissions.py" line="29"/>
        <source>Export missions</source>
        <translation>导出任务</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/exportmissions.py" line="32"/>
        <source>Missions</source>
        <translation>任务</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/exportmissions.py" line="42"/>
        <source>Writes the mission files of planned flights: one folder per zone (one drone), one file per flight and format, for the drone&apos;s app or ground station.

WAYPOINTS: the Waypoints layer of Plan trajectories for views or Plan flights per drone (PointZ with absolute heights, or a z_m field; zone, flight, sequence, action, heading_deg and pitch_deg), in any CRS. Each flight&apos;s first waypoint is its take-off point on the ground.

FORMATS, any of: kml (Google Earth, zone_&lt;k&gt;/z&lt;k&gt;_f&lt;j&gt;.kml, plus zone_&lt;k&gt;/zone_&lt;k&gt;.kml and site.kml), wpml (DJI WPML, z&lt;k&gt;_f&lt;j&gt;.kmz for DJI Pilot 2; needs a DJI drone and a camera it carries), plan (QGroundControl .plan) and wpl (QGC WPL 110 .waypoints, for Mission Planner). Empty: every format the DRONE and CAMERA can fly. FIRMWARE, px4 or ardupilot, sets the commands of the .plan and .waypoints files. Every mission is checked before the first file is written; files of the same name in MISSIONS are replaced.

DRONE (P4RTK, M300, M350, M400, M3E, M4E, M4T, M3D, M3TD, M4D, M4TD, QUAD) and CAMERA (P1, FC6310R, PSDK102S, IXM-RS150F, M3E, M3T, M30T, M3D, M3TD, M4E, M4T, M4D, M4TD; empty: the drone&apos;s own camera, else the P1) name the DJI WPML drone and payload. SPEED is the cruise speed (m/s; empty: the drone preset&apos;s); the layer&apos;s leg speeds and hovers (speed_m_s, hold_s: views shot on the move) are kept, or, with SHOT_TIME, each view hovers SHOT_TIME s for its photo.

Heights: HEIGHT_REF relative writes heights above the take-off point; egm96 (orthometric) and wgs84 (ellipsoidal, for kml and wpml only: .plan and .waypoints take egm96 or relative) write absolute heights, which need the VERTICAL_DATUM of the site&apos;s heights (unknown: what the layer&apos;s CRS says, usually nothing) and an EGM96 geoid grid (GEOID, empty: the system&apos;s egm96_15.gtx of proj-data). Without them the export stops rather than write wrong heights.

Outputs: MISSIONS, the folder, and FILE_COUNT, the number of files written.</source>
        <translation>写出已规划航线的任务文件：每个分区（一架无人机）一个文件夹，每条航线每种格式一个文件，供无人机应用或地面站使用。

WAYPOINTS：“规划视角航线”或“按无人机规划航线”的航点图层（带绝对高度的 PointZ，或带 z_m 字段；zone、flight、sequence、action、heading_deg 和 pitch_deg），可为任意坐标系。每条航线的第一个航点是其地面上的起飞点。

FORMATS，可选：kml（Google Earth，zone_&lt;k&gt;/z&lt;k&gt;_f&lt;j&gt;.kml，另有 zone_&lt;k&gt;/zone_&lt;k&gt;.kml 和 site.kml）、wpml（DJI WPML，用于 DJI Pilot 2 的 z&lt;k&gt;_f&lt;j&gt;.kmz；需要 DJI 无人机及其可搭载的相机）、plan（QGroundControl .plan）和 wpl（QGC WPL 110 .waypoints，用于 Mission Planner）。留空：DRONE 与 CAMERA 可飞行的所有格式。FIRMWARE（px4 或 ardupilot）决定 .plan 与 .waypoints 文件的指令。写入第一个文件前会检查所有任务；MISSIONS 中同名文件会被替换。

DRONE（P4RTK、M300、M350、M400、M3E、M4E、M4T、M3D、M3TD、M4D、M4TD、QUAD）与 CAMERA（P1、FC6310R、PSDK102S、IXM-RS150F、M3E、M3T、M30T、M3D、M3TD、M4E、M4T、M4D、M4TD；留空：无人机自带的相机，否则为 P1）指定 DJI WPML 的无人机与负载。SPEED 为巡航速度（米/秒；留空：按无人机预设）；保留图层中的航段速度与悬停（speed_m_s、hold_s：飞行中拍照的视角）；给定 SHOT_TIME 时每个视角拍照悬停 SHOT_TIME 秒。

高度：HEIGHT_REF 为 relative 时写入相对起飞点的高度；egm96（正高）与 wgs84（椭球高，仅用于 kml 和 wpml：.plan 与 .waypoints 只接受 egm96 或 relative）写入绝对高度，需要场地高度的 VERTICAL_DATUM（unknown：按图层坐标系所示，通常无此信息）以及 EGM96 大地水准面格网（GEOID，留空：系统中 proj-data 的 egm96_15.gtx）。缺少它们时导出会停止，而不会写入错误的高度。

输出：MISSIONS，即文件夹；FILE_COUNT，写入的文件数量。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/exportmissions.py" line="74"/>
        <source>Waypoints (from Plan trajectories or Plan flights)</source>
        <translation>航点（来自“规划视角航线”或“按无人机规划航线”）</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/exportmissions.py" line="85"/>
        <source>Cancelled: no files were written.</source>
        <translation>已取消：未写入任何文件。</translation>
    </message>
</context>
<context>
    <name>FlightParameters</name>
    <message>
        <location filename="../processing/flight_params.py" line="145"/>
        <source>Zones</source>
        <translation>分区</translation>
    </message>
    <message>
        <location filename="../processing/flight_params.py" line="146"/>
        <source>Sub-zones</source>
        <translation>子分区</translation>
    </message>
    <message>
        <location filename="../processing/flight_params.py" line="147"/>
        <source>Flights</source>
        <translation>航线</translation>
    </message>
    <message>
        <location filename="../processing/flight_params.py" line="148"/>
        <source>Waypoints</source>
        <translation>航点</translation>
    </message>
    <message>
        <location filename="../processing/flight_params.py" line="149"/>
        <source>Optimised views</source>
        <translation>优化视角</translation>
    </message>
    <message>
        <location filename="../processing/flight_params.py" line="162"/>
        <source>Report</source>
        <translation>报告</translation>
    </message>
    <message>
        <location filename="../processing/flight_params.py" line="162"/>
        <source>JSON files (*.json)</source>
        <translation>JSON 文件 (*.json)</translation>
    </message>
    <message>
        <location filename="../processing/flight_params.py" line="171"/>
        <source>Number of flights</source>
        <translation>航线数量</translation>
    </message>
    <message>
        <location filename="../processing/flight_params.py" line="278"/>
        <source>{0} optimised views; {1} % of the evaluation points at level I.</source>
        <translation>{0} 个优化视角；{1} % 的评估点达到 I 级。</translation>
    </message>
    <message>
        <location filename="../processing/flight_params.py" line="356"/>
        <source>Zone {0}: {1} m2, {2} flights, {3} km, {4} min, {5} view and {6} interpolated images.</source>
        <translation>分区 {0}：{1} 平方米，{2} 条航线，{3} 公里，{4} 分钟，{5} 张视角影像和 {6} 张插值影像。</translation>
    </message>
    <message>
        <location filename="../processing/flight_params.py" line="273"/>
        <source>Supplementary flight: {0} new views to the {1} existing images; level I {2} % before, {3} % after.</source>
        <translation>补充航线：在 {1} 张已有影像之外新增 {0} 个视点；I 级比例之前 {2} %，之后 {3} %。</translation>
    </message>
</context>
<context>
    <name>FullPipelineAlgorithm</name>
    <message>
        <location filename="../processing/algorithms/fullpipeline.py" line="31"/>
        <source>Plan flights and export missions</source>
        <translation>规划航线并导出任务</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/fullpipeline.py" line="34"/>
        <source>Flights</source>
        <translation>航线</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/fullpipeline.py" line="44"/>
        <source>Runs the whole OVP pipeline: plans the optimised views of a site, the zones, sub-zones and flights per drone and battery, as Plan flights per drone does, then writes the mission files of the flights, as Export missions does with its Waypoints.

Site, camera, view, zone and flight parameters: the same as in Plan flights per drone (the site, MARGIN, MIN_AGL and the flight area FLIGHT_AREA and EXTENT_BUFFER; CAMERA, GSD or DISTANCE, OVERLAP, TH and the advanced view parameters; DRONES or your ZONES, DRONE, TAKEOFF, ENDURANCE_MIN, RESERVE_MIN, SPEED, PHOTO_INTERVAL, SHOT_TIME, SUBZONE_AREA), and so is its safety audit: a flight closer than the margin to an obstacle, below the minimum height above ground or outside the flight area stops the run with an error before anything is written.

Mission parameters: the same as in Export missions. FORMATS (kml, wpml, plan, wpl; empty: every one the DRONE and CAMERA can fly; the CAMERA of the views, empty: the DRONE&apos;s own camera, else the P1, is the DJI WPML payload, so Custom gives no wpml), FIRMWARE (px4 or ardupilot), HEIGHT_REF (relative, egm96 or wgs84), VERTICAL_DATUM of the site&apos;s heights (unknown, egm96 or wgs84) and GEOID (an EGM96 grid; empty: the system&apos;s), which absolute heights need; they are checked before anything is planned.

Outputs: the layers and report of Plan flights per drone (Zones, Sub-zones, Flights, Waypoints, Optimised views, REPORT, FLIGHT_COUNT) and MISSIONS, the folder with zone_&lt;k&gt;/z&lt;k&gt;_f&lt;j&gt;.&lt;ext&gt; per flight and format (FILE_COUNT files). Every mission is checked before the first file or layer is written; a cancelled run writes nothing.

Run time: the view planning takes most of it (about 30 s for the sample campus).</source>
        <translation>运行完整的 OVP 流程：规划场地的优化视角，按无人机与电池规划分区、子分区和航线（与“按无人机规划航线”相同），然后写出航线的任务文件（与“导出任务”处理其航点相同）。

场地、相机、视角、分区与航线参数：与“按无人机规划航线”相同（场地、MARGIN、MIN_AGL 以及飞行区域 FLIGHT_AREA 和 EXTENT_BUFFER；CAMERA、GSD 或 DISTANCE、OVERLAP、TH 以及高级视角参数；DRONES 或自定义 ZONES、DRONE、TAKEOFF、ENDURANCE_MIN、RESERVE_MIN、SPEED、PHOTO_INTERVAL、SHOT_TIME、SUBZONE_AREA），其安全审核也相同：若某条航线距障碍物小于安全距离、低于最低离地高度或超出飞行区域，运行会在写入任何内容之前以错误终止。

任务参数：与“导出任务”相同。FORMATS（kml、wpml、plan、wpl；留空：DRONE 与 CAMERA 可飞行的所有格式；视角的 CAMERA（留空：DRONE 自带的相机，否则为 P1）即 DJI WPML 负载，因此 Custom 不生成 wpml）、FIRMWARE（px4 或 ardupilot）、HEIGHT_REF（relative、egm96 或 wgs84）、场地高度的 VERTICAL_DATUM（unknown、egm96 或 wgs84）以及 GEOID（EGM96 格网；留空：系统自带），绝对高度需要它们；它们在任何规划之前检查。

输出：“按无人机规划航线”的图层与报告（分区、子分区、航线、航点、优化视角、REPORT、FLIGHT_COUNT），以及 MISSIONS，即每条航线每种格式一个 zone_&lt;k&gt;/z&lt;k&gt;_f&lt;j&gt;.&lt;ext&gt; 的文件夹（FILE_COUNT 个文件）。写入第一个文件或图层前会检查所有任务；取消的运行不写入任何内容。

运行时间：大部分用于视角规划（示例校园约 30 秒）。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/fullpipeline.py" line="86"/>
        <source>Cancelled: no outputs were written.</source>
        <translation>已取消：未写入任何输出。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/fullpipeline.py" line="69"/>
        <source>Supplementary flight: EXISTING is the folder of the missions already flown (any format ovp evaluate reads, e.g. the missions folder of an earlier run). Their photos count as views already taken in every point&apos;s reconstructability; the plan adds only the views that the points they leave below level I need, and its zones, flights and missions hold the new views only. The log and the report (supplement) give level I before (the existing photos alone) and after (both). When the existing photos leave nothing to add, the run stops with that message and writes nothing.</source>
        <translation>补充航线：EXISTING 为已飞任务的文件夹（ovp evaluate 可读的任意格式，例如先前运行的 missions 文件夹）。其照片作为已拍摄的视点计入每个点的可重建性；规划只添加这些照片未达到 I 级的点所需的视点，其分区、航线和任务只包含新视点。日志和报告（supplement）给出之前（仅已有照片）和之后（两者合计）的 I 级比例。已有照片无需补充时，运行以该消息停止且不写出任何内容。</translation>
    </message>
</context>
<context>
    <name>MissionParameters</name>
    <message>
        <location filename="../processing/mission_params.py" line="88"/>
        <source>Camera (the DJI WPML payload)</source>
        <translation>相机（DJI WPML 负载）</translation>
    </message>
    <message>
        <location filename="../processing/mission_params.py" line="85"/>
        <source>Geoid grids (*.gtx *.tif *.tiff)</source>
        <translation>大地水准面格网 (*.gtx *.tif *.tiff)</translation>
    </message>
    <message>
        <location filename="../processing/mission_params.py" line="90"/>
        <source>Mission folder</source>
        <translation>任务文件夹</translation>
    </message>
    <message>
        <location filename="../processing/mission_params.py" line="93"/>
        <source>Number of mission files</source>
        <translation>任务文件数量</translation>
    </message>
    <message>
        <location filename="../processing/mission_params.py" line="159"/>
        <source>{0} mission files ({1}) for {2} flights in {3}.</source>
        <translation>已在 {3} 中为 {2} 条航线写入 {0} 个任务文件（{1}）。</translation>
    </message>
</context>
<context>
    <name>OvpAlgorithm</name>
    <message>
        <location filename="../processing/algorithms/base.py" line="125"/>
        <source>{0}: the layer style could not be stored in {1} ({2}).</source>
        <translation>{0}：无法将图层样式保存到 {1}（{2}）。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/base.py" line="140"/>
        <source>the layer does not open</source>
        <translation>无法打开该图层</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/base.py" line="142"/>
        <source>the style does not load</source>
        <translation>无法加载该样式</translation>
    </message>
</context>
<context>
    <name>OvpOptions</name>
    <message>
        <location filename="../core/options.py" line="42"/>
        <source>Unit: {0}.</source>
        <translation>单位：{0}。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="43"/>
        <source>Default: {0}.</source>
        <translation>默认：{0}。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="44"/>
        <source>Optional.</source>
        <translation>可选。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Building footprints</source>
        <translation>建筑轮廓</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Building footprints: any OGR polygon layer (GPKG, GeoJSON, Shapefile).</source>
        <translation>建筑轮廓：任意 OGR 面图层（GPKG、GeoJSON、Shapefile）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Layer of a multi-layer footprint file</source>
        <translation>多图层轮廓文件中的图层</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Layer of a multi-layer footprint file.</source>
        <translation>多图层轮廓文件中的图层。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Height field (empty: detect)</source>
        <translation>高度字段（留空：自动识别）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Attribute with the building height.</source>
        <translation>存放建筑高度的属性字段。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>detect height, HEIGHT, building:height, building:levels, ...</source>
        <translation>自动识别 height、HEIGHT、building:height、building:levels 等</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Default height for footprints without one (m; empty: skip them)</source>
        <translation>无高度轮廓的默认高度（米；留空：跳过这些轮廓）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Height for footprints without one.</source>
        <translation>无高度的轮廓所用的高度。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>skip them</source>
        <translation>跳过这些轮廓</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Storey height for storey fields (m)</source>
        <translation>楼层字段的层高（米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Metres per storey for level counts.</source>
        <translation>按层数计算高度时每层的米数。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Ground elevation without a DTM (m)</source>
        <translation>无 DTM 时的地面高程（米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Ground height when there is no DTM.</source>
        <translation>没有 DTM 时的地面高度。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>0, or from the DSM</source>
        <translation>0，或取自 DSM</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Digital surface model (DSM)</source>
        <translation>数字表面模型（DSM）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Digital surface model raster: roofs per footprint, or a height-field model alone.</source>
        <translation>数字表面模型栅格：每个轮廓的屋顶，或单独构成高度场模型。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Digital terrain model (DTM)</source>
        <translation>数字地形模型（DTM）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Digital terrain model raster: the ground.</source>
        <translation>数字地形模型栅格：地面。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Tiers: split multi-level roofs (needs a DSM)</source>
        <translation>分层：拆分多级屋顶（需要 DSM）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Split footprints whose DSM roof has several levels into stacked boxes.</source>
        <translation>将 DSM 屋顶有多个高度层的轮廓拆分为叠放的盒体。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Mesh (OBJ, PLY, GLB, glTF, STL)</source>
        <translation>网格（OBJ、PLY、GLB、glTF、STL）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Rough model mesh (OBJ, PLY, GLB/glTF, STL).</source>
        <translation>粗略模型网格（OBJ、PLY、GLB/glTF、STL）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Mesh CRS</source>
        <translation>网格坐标参考系</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>CRS of the mesh coordinates (e.g. EPSG:32649).</source>
        <translation>网格坐标的坐标参考系（例如 EPSG:32649）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Mesh origin X,Y,Z (in the mesh CRS)</source>
        <translation>网格原点 X,Y,Z（网格坐标参考系中）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Offset added to the mesh coordinates, in {mesh_crs}.</source>
        <translation>加到网格坐标上的偏移量，单位为 {mesh_crs} 的坐标。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Mesh metadata.xml (ContextCapture SRS and origin)</source>
        <translation>网格 metadata.xml（ContextCapture 的 SRS 与原点）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>ContextCapture-style metadata.xml with SRS and SRSOrigin.</source>
        <translation>含 SRS 与 SRSOrigin 的 ContextCapture 风格 metadata.xml。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Mesh similarity transform S,RZ,TX,TY,TZ</source>
        <translation>网格相似变换 S,RZ,TX,TY,TZ</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Similarity transform for BIM/CAD meshes: scale, rotation about z (deg), translation; or 7 numbers S,RX,RY,RZ,TX,TY,TZ.</source>
        <translation>BIM/CAD 网格的相似变换：比例、绕 z 轴旋转（度）、平移；或 7 个数 S,RX,RY,RZ,TX,TY,TZ。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Mesh up axis</source>
        <translation>网格向上轴</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>Mesh axis that points up (auto: Y for glTF/GLB, else Z).</source>
        <translation>网格中指向上方的轴（auto：glTF/GLB 为 Y，其余为 Z）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>CityJSON file (buildings; 1.0, 1.1, 2.0)</source>
        <translation>CityJSON 文件（建筑物；1.0、1.1、2.0）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>CityJSON 1.0/1.1/2.0 file: its Building objects (and their BuildingParts) are the rough model; the ground is the lowest vertex of each building, or the DTM.</source>
        <translation>CityJSON 1.0/1.1/2.0 文件：其 Building 对象（及其 BuildingPart）构成粗略模型；地面取每栋建筑的最低顶点，或取自 DTM。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>CityJSON CRS (when the file has no referenceSystem)</source>
        <translation>CityJSON 坐标参考系（文件没有 referenceSystem 时）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>CRS of the CityJSON vertices when metadata.referenceSystem is missing (e.g. EPSG:7415); wins over the file&apos;s.</source>
        <translation>CityJSON 缺少 metadata.referenceSystem 时其顶点的坐标参考系（例如 EPSG:7415）；优先于文件中的设置。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>CityJSON: highest LoD to use (e.g. 1.2 or 2.2; empty: the highest)</source>
        <translation>CityJSON：使用的最高 LoD（如 1.2 或 2.2；留空：最高可用）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>CityJSON: per building the highest LoD up to this one (e.g. 1.2, 2.2).</source>
        <translation>CityJSON：每栋建筑使用不超过此值的最高 LoD（例如 1.2、2.2）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>the highest it has</source>
        <translation>其最高 LoD</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>CityJSON model: mesh (the surfaces) or boxes (one per building part)</source>
        <translation>CityJSON 模型：mesh（网格，即原表面）或 boxes（盒体，每个建筑部件一个）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="128"/>
        <source>CityJSON model: mesh (the surfaces as they are) or boxes (one per building part, up to its highest vertex).</source>
        <translation>CityJSON 模型：mesh（原样使用表面）或 boxes（每个建筑部件一个盒体，高至其最高顶点）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>Safety margin around the model (m)</source>
        <translation>模型周围的安全距离（米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>Horizontal dilation of the rough model: the safety margin.</source>
        <translation>粗略模型的水平膨胀量：安全距离。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>Vertical safety margin (m; empty: the margin)</source>
        <translation>垂直安全距离（米；留空：同安全距离）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>Vertical dilation of the rough model.</source>
        <translation>粗略模型的垂直膨胀量。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>Minimum flying height above ground (m)</source>
        <translation>最低离地飞行高度（米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>Minimum flying height above ground.</source>
        <translation>离地最低飞行高度。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>Without a DSM or mesh, flights stay within this distance of the footprints (m; empty: the viewing distance + margin + 1 m)</source>
        <translation>无 DSM 或网格时，航线与建筑轮廓保持在此距离以内（米；留空：观测距离 + 安全距离 + 1 米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>Without a DSM or mesh, flights stay within this distance of the footprints.</source>
        <translation>没有 DSM 或网格时，航线保持在轮廓的此距离以内。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>the viewing distance + margin + 1</source>
        <translation>拍摄距离 + 安全距离 + 1</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>Nodata holes inside a DSM or mesh</source>
        <translation>DSM 或网格内的无数据空洞</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>Nodata holes inside a DSM or mesh: obstacles as high as the highest cell around them, or no-fly columns.</source>
        <translation>DSM 或网格内的无数据空洞：视为与周围最高像元等高的障碍物，或视为禁飞柱。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>Allowed flight area (optional)</source>
        <translation>允许飞行区域（可选）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>No-fly zones (polygons; optional floor_m, ceiling_m fields)</source>
        <translation>禁飞区（多边形；可选字段 floor_m、ceiling_m）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>No-fly floor_m/ceiling_m measured from</source>
        <translation>禁飞区 floor_m/ceiling_m 的起算基准</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>Polygons that flights stay inside, instead of the area the data covers less the safety margin; where it reaches beyond the data, flights keep {min_agl} above the highest known obstacle within 50 m.</source>
        <translation>航线须位于其内的多边形，取代数据覆盖范围减去安全距离的区域；超出数据范围处，航线在 50 米内已知最高障碍物之上保持 {min_agl}。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>Camera</source>
        <translation>相机</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="228"/>
        <source>Custom camera: focal length (mm)</source>
        <translation>自定义相机：焦距（毫米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="228"/>
        <source>Custom camera: focal length.</source>
        <translation>自定义相机：焦距。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="228"/>
        <source>Custom camera: sensor size (mm)</source>
        <translation>自定义相机：传感器尺寸（毫米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="228"/>
        <source>Custom camera: sensor width and height.</source>
        <translation>自定义相机：传感器宽度和高度。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="228"/>
        <source>Custom camera: sensor width (mm)</source>
        <translation>自定义相机：传感器宽度（毫米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="228"/>
        <source>Custom camera: sensor height (mm)</source>
        <translation>自定义相机：传感器高度（毫米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="228"/>
        <source>Custom camera: image size (pixels)</source>
        <translation>自定义相机：图像尺寸（像素）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="228"/>
        <source>Custom camera: image width and height.</source>
        <translation>自定义相机：图像宽度和高度。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="228"/>
        <source>Custom camera: image width (pixels)</source>
        <translation>自定义相机：图像宽度（像素）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="228"/>
        <source>Custom camera: image height (pixels)</source>
        <translation>自定义相机：图像高度（像素）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="228"/>
        <source>Custom camera: gimbal pitch limits MIN,MAX (deg)</source>
        <translation>自定义相机：云台俯仰范围 MIN,MAX（度）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="228"/>
        <source>Custom camera: gimbal pitch limits.</source>
        <translation>自定义相机：云台俯仰范围。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>Ground sampling distance (m per pixel)</source>
        <translation>地面采样距离（米/像素）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Target ground sampling distance.</source>
        <translation>目标地面采样距离。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Viewing distance (m; overrides the GSD)</source>
        <translation>观测距离（米；覆盖 GSD）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Viewing distance instead of a GSD.</source>
        <translation>以拍摄距离代替 GSD。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Image overlap (between 0 and 1)</source>
        <translation>影像重叠度（0 到 1 之间）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Image overlap for the Poisson-disk size, in (0, 1).</source>
        <translation>用于泊松圆盘尺寸的影像重叠度，取值在 (0, 1) 内。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Reconstructability threshold TH</source>
        <translation>可重建性阈值 TH</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Reconstructability every constraint point needs (level I).</source>
        <translation>每个约束点所需的可重建性（I 级）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Farthest distance that counts (m; empty: twice the viewing distance)</source>
        <translation>计入的最远距离（米；留空：观测距离的两倍）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Farthest distance that counts.</source>
        <translation>计入的最远距离。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>2 x viewing distance</source>
        <translation>2 倍拍摄距离</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Random seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Random seed.</source>
        <translation>随机种子。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Initial view spacing (fraction of the disk size)</source>
        <translation>初始视角间距（圆盘大小的比例）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Initial views at this fraction of the disk size D (1 = the paper&apos;s density).</source>
        <translation>初始视角间距为圆盘尺寸 D 的此比例（1 = 论文中的密度）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Constraint point spacing (m)</source>
        <translation>约束点间距（米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Spacing of the points the optimiser keeps reconstructable.</source>
        <translation>优化器保证可重建的点的间距。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Ground constraint point spacing (m; empty: the constraint spacing)</source>
        <translation>地面约束点间距（米；留空：同约束点间距）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Spacing of constraint points on open ground (4 plans faster, with more ground below level I).</source>
        <translation>开阔地面上约束点的间距（取 4 规划更快，但更多地面低于 I 级）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Evaluation point spacing (m)</source>
        <translation>评估点间距（米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Spacing of the independent evaluation points.</source>
        <translation>独立评估点的间距。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Ground sampled around the buildings (m)</source>
        <translation>建筑周围采样的地面范围（米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Sample the ground within this distance of the buildings.</source>
        <translation>在建筑周围此距离内对地面采样。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Highest view above the ground (m)</source>
        <translation>视角离地最大高度（米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Highest view above the ground.</source>
        <translation>视角离地的最高高度。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Substitute better neighbouring views (step 2)</source>
        <translation>替换为更好的相邻视角（第 2 步）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Skip the optimiser&apos;s step 2 (substituting better neighbouring views).</source>
        <translation>跳过优化器第 2 步（替换为更好的相邻视角）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Rounds of step 1 again after step 2, then step 2 (0: one pass)</source>
        <translation>第 2 步之后再次执行第 1 步、再执行第 2 步的轮数（0：只执行一遍）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Run step 1 again after step 2, then step 2, up to this many times (0 = one pass).</source>
        <translation>第 2 步之后再运行第 1 步、然后第 2 步，最多重复此次数（0 = 只运行一遍）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="309"/>
        <source>Dask worker processes for the zones (empty: automatic; 0: in this process)</source>
        <translation>规划各分区的 Dask 工作进程数（留空：自动；0：在本进程内）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="309"/>
        <source>Dask worker processes for the zones (0 = plan the zones one after another in this process).</source>
        <translation>用于各区域的 Dask 工作进程数（0 = 在本进程中逐个规划区域）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="309"/>
        <source>a local cluster of one per core when Dask is installed and the site is large</source>
        <translation>已安装 Dask 且场地较大时，每个核心一个进程的本地集群</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="309"/>
        <source>Threads of each Dask worker</source>
        <translation>每个 Dask 工作进程的线程数</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="309"/>
        <source>Threads of each Dask worker.</source>
        <translation>每个 Dask 工作进程的线程数。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="309"/>
        <source>Running Dask scheduler (tcp://host:8786; empty: a local cluster)</source>
        <translation>正在运行的 Dask 调度器（tcp://host:8786；留空：本地集群）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="309"/>
        <source>Use a running Dask scheduler (tcp://host:8786) instead of a local cluster.</source>
        <translation>使用正在运行的 Dask 调度器（tcp://host:8786），而非本地集群。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="309"/>
        <source>Zone halo (m)</source>
        <translation>区域外延（米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="309"/>
        <source>A zone&apos;s optimiser may also keep views made for model points this far outside it (0: its own only; the next zones&apos; views count for its border points once the zones are merged).</source>
        <translation>区域的优化器也可保留为区域外此距离内模型点生成的视角（0：仅限本区域；区域合并后，相邻区域的视角也计入其边界点）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="309"/>
        <source>Memory budget of the run (GB; empty: 60 % of the RAM)</source>
        <translation>本次运行的内存预算（GB；留空：内存的 60 %）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="309"/>
        <source>Memory the run may take; a zone whose visibility (estimated before allocating) exceeds its share is split into smaller parts.</source>
        <translation>本次运行可用的内存；可见性（分配前估算）超出其份额的区域会被拆分为更小的部分。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="309"/>
        <source>60 % of the RAM</source>
        <translation>内存的 60 %</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Number of drones (zones)</source>
        <translation>无人机数量（分区数）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Number of drones = zones.</source>
        <translation>无人机数量 = 区域数量。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Drone</source>
        <translation>无人机</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Your own zones (polygons; empty: automatic)</source>
        <translation>自定义分区（多边形；留空：自动）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Your own zone polygons (a vector layer) instead of automatic zones.</source>
        <translation>用自己的区域多边形（矢量图层）代替自动划分的区域。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Take-off points (one for all zones or one per zone)</source>
        <translation>起飞点（所有分区共用一个或每个分区一个）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Take-off point(s): a point layer (one per zone, or one for all) or LON,LAT.</source>
        <translation>起飞点：点图层（每个区域一个，或全部共用一个）或 LON,LAT。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Battery endurance (min; empty: the drone&apos;s)</source>
        <translation>电池续航（分钟；留空：按无人机预设）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Battery endurance.</source>
        <translation>电池续航时间。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>from the drone preset</source>
        <translation>取自无人机预设</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Battery reserve at landing (min; empty: the drone&apos;s)</source>
        <translation>降落时保留电量（分钟；留空：按无人机预设）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Battery reserve at landing.</source>
        <translation>降落时的电池余量。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Cruise speed (m/s; empty: the drone&apos;s)</source>
        <translation>巡航速度（米/秒；留空：按无人机预设）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Cruise speed.</source>
        <translation>巡航速度。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Seconds between photos on survey legs</source>
        <translation>测量航段上的拍照间隔（秒）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Seconds between interpolated photos on survey legs.</source>
        <translation>测量航段上插值拍照的间隔秒数。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Hover at every view for the shot (s; empty: shoot on the move)</source>
        <translation>每个视角拍照悬停时间（秒；留空：飞行中拍照）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Hover this long at every view for the shot, instead of shooting on the move (slowing down through each view so that the motion blur stays under half a pixel, and hovering only where the turn to the view needs it).</source>
        <translation>在每个视角悬停这么长时间拍照，而不是飞行中拍照（飞行中拍照：经过每个视角时减速，使运动模糊小于半个像素，仅在转向该视角需要时悬停）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>shoot on the move</source>
        <translation>飞行中拍照</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Exposure time of the photos (s; empty: the camera&apos;s)</source>
        <translation>照片曝光时间（秒；留空：相机预设值）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Exposure time the photos are shot with: the speed through a view is 0.5 pixel x GSD / exposure.</source>
        <translation>拍照所用的曝光时间：经过视角的速度为 0.5 像素 × GSD / 曝光时间。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>from the camera preset, 1/1000 s</source>
        <translation>取自相机预设，1/1000 秒</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Building footprint per sub-zone (m2)</source>
        <translation>每个子分区的建筑占地面积（平方米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Building footprint per sub-zone.</source>
        <translation>每个子区域的建筑占地面积。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="374"/>
        <source>Mission formats (empty: every one the drone can fly)</source>
        <translation>任务格式（留空：无人机可飞行的所有格式）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="374"/>
        <source>Mission formats, comma-separated: kml, wpml (DJI KMZ), plan (QGroundControl), wpl (QGC WPL 110), or all; auto = all the drone and camera can fly (wpml only for DJI drone/payload presets).</source>
        <translation>任务格式，以逗号分隔：kml、wpml（DJI KMZ）、plan（QGroundControl）、wpl（QGC WPL 110）或 all；auto = 该无人机和相机可执行的所有格式（wpml 仅适用于 DJI 无人机/负载预设）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="374"/>
        <source>Autopilot of the .plan and .waypoints files</source>
        <translation>.plan 与 .waypoints 文件的飞控</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="374"/>
        <source>Autopilot of the .plan/.waypoints files.</source>
        <translation>.plan/.waypoints 文件所用的飞控。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="374"/>
        <source>Heights in the mission files</source>
        <translation>任务文件中的高度</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="374"/>
        <source>Heights in the mission files: relative to the take-off point&apos;s ground, egm96 (orthometric/AMSL) or wgs84 (ellipsoidal; DJI WPML and KML only); absolute heights need the vertical datum of the site&apos;s heights and an EGM96 geoid grid.</source>
        <translation>任务文件中的高度：相对起飞点地面、egm96（正高/海拔）或 wgs84（椭球高；仅 DJI WPML 和 KML）；绝对高度需要场地高度的垂直基准和 EGM96 大地水准面格网。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>Vertical datum of the site&apos;s heights</source>
        <translation>场地高程的垂直基准</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="374"/>
        <source>Datum of the site&apos;s heights (DSM/DTM/footprint/mesh).</source>
        <translation>场地高度（DSM/DTM/轮廓/网格）的基准。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="374"/>
        <source>from a compound or 3D input CRS, else unknown</source>
        <translation>取自复合或三维输入坐标参考系，否则未知</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="374"/>
        <source>EGM96 geoid grid (.gtx or GeoTIFF; empty: the system&apos;s)</source>
        <translation>EGM96 大地水准面格网（.gtx 或 GeoTIFF；留空：系统自带）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="374"/>
        <source>EGM96 geoid grid (.gtx or GeoTIFF).</source>
        <translation>EGM96 大地水准面格网（.gtx 或 GeoTIFF）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>Grid pattern</source>
        <translation>网格模式</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>penta: nadir + 4 obliques from every station in one pass; single: a nadir pass and four oblique passes (gimbal -45°).</source>
        <translation>penta：每个站点一次飞行拍摄垂直 + 4 个倾斜影像；single：一次垂直飞行加四次倾斜飞行（云台 -45°）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>penta for PSDK102S and IXM-RS150F, else single</source>
        <translation>PSDK102S 和 IXM-RS150F 为 penta，其余为 single</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>Nadir GSD on the ground, as ovp plan&apos;s.</source>
        <translation>地面上的垂直 GSD，与 ovp plan 相同。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>Forward and side overlap F,S (%)</source>
        <translation>航向和旁向重叠度 F,S（%）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>Forward and side overlap in percent (the usual grid defaults; the paper&apos;s oblique flights used 85,85).</source>
        <translation>航向和旁向重叠度百分比（常用网格默认值；论文中的倾斜飞行用 85,85）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>Heading of the grid lines (deg)</source>
        <translation>网格航线方向（度）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>Heading of the lines, degrees clockwise from north.</source>
        <translation>航线方向，自正北顺时针的度数。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>along the site&apos;s longest side</source>
        <translation>沿场地最长边</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>Grid buffer beyond the buildings (m)</source>
        <translation>网格超出建筑的缓冲距离（米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>How far the grid reaches beyond the buildings.</source>
        <translation>网格超出建筑的距离。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>the flight height x tan 45°, so the obliques see the outer facades</source>
        <translation>飞行高度 x tan 45°，使倾斜影像能拍到外立面</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>Highest flight above the ground (m)</source>
        <translation>离地最高飞行高度（米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>Highest flight above the ground.</source>
        <translation>离地最高飞行高度。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>Mission files</source>
        <translation>任务文件</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>Mission file (.kmz, .plan, .waypoints, .kml) or a folder of them.</source>
        <translation>任务文件（.kmz、.plan、.waypoints、.kml）或包含它们的文件夹。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>Views layer</source>
        <translation>视角图层</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>A views layer (PointZ + heading_deg, pitch_deg) as ovp views/plan write it.</source>
        <translation>视角图层（PointZ + heading_deg、pitch_deg），格式同 ovp views/plan 的输出。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>Layer of the views file</source>
        <translation>视角文件中的图层</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>Layer of the views file.</source>
        <translation>视角文件中的图层。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>Datum of the site&apos;s heights.</source>
        <translation>场地高度的基准。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>from a compound or 3D input CRS, else taken as the missions&apos;</source>
        <translation>取自复合或三维输入坐标参考系，否则采用任务的基准</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>EGM96 geoid grid (empty: the system&apos;s)</source>
        <translation>EGM96 大地水准面格网（留空：使用系统自带的）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>EGM96 geoid grid for missions whose absolute heights are in another datum than the site&apos;s.</source>
        <translation>用于绝对高度基准与场地不同的任务的 EGM96 大地水准面格网。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>Home height tolerance (m)</source>
        <translation>起飞点高度容差（米）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>A declared home height further than this from the site&apos;s ground at home is flagged.</source>
        <translation>声明的返航点高度与场地在该处的地面相差超过此值时予以标记。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>Exit with status 3 when the audit finds a problem</source>
        <translation>审核发现问题时以状态 3 退出</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>Exit with status 3 when the audit finds a problem.</source>
        <translation>审核发现问题时以状态 3 退出。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="459"/>
        <source>Plan folders</source>
        <translation>规划文件夹</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="459"/>
        <source>Plan folders, each with report.json and site.gpkg.</source>
        <translation>规划文件夹，每个包含 report.json 和 site.gpkg。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="459"/>
        <source>Labels (comma-separated)</source>
        <translation>标签（逗号分隔）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="459"/>
        <source>One label per plan (default: the folder names); KIND:LABEL also sets the family drawn as one line in the trade-off curve.</source>
        <translation>每个规划一个标签（默认：文件夹名）；KIND:LABEL 还设置在权衡曲线中画成一条线的类别。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="459"/>
        <source>Reference t_h of the levels.</source>
        <translation>各等级的参考 t_h。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="459"/>
        <source>the first plan&apos;s t_h</source>
        <translation>第一个规划的 t_h</translation>
    </message>
    <message>
        <location filename="../processing/site_params.py" line="90"/>
        <source>Meshes (*.obj *.ply *.glb *.gltf *.stl)</source>
        <translation>网格文件 (*.obj *.ply *.glb *.gltf *.stl)</translation>
    </message>
    <message>
        <location filename="../processing/site_params.py" line="91"/>
        <source>Metadata (*.xml)</source>
        <translation>元数据 (*.xml)</translation>
    </message>
    <message>
        <location filename="../processing/site_params.py" line="92"/>
        <source>CityJSON (*.json)</source>
        <translation>CityJSON 文件 (*.json)</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="459"/>
        <source>Reference reconstructability threshold TH (empty: the first plan&apos;s)</source>
        <translation>参考可重建性阈值 TH（留空：取第一个方案的）</translation>
    </message>
    <message>
        <location filename="../core/evaluation/baseline.py" line="589"/>
        <source>Hover per photo (0: photos on the move, as grid apps fly).</source>
        <translation>每张照片的悬停时间（0：飞行中拍照，与常见网格航测应用一样）。</translation>
    </message>
    <message>
        <location filename="../core/evaluation/baseline.py" line="590"/>
        <source>Not used: a grid&apos;s photos are its stations, none in between.</source>
        <translation>未使用：网格的照片就是其站点，站点之间不拍照。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="47"/>
        <source>the drone&apos;s own camera, else P1</source>
        <translation>无人机自带的相机，否则为 P1</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="228"/>
        <source>Camera preset: P1, FC6310R, PSDK102S, IXM-RS150F, M3E, M3T, M30T, M3D, M3TD, M4E, M4T, M4D, M4TD, or a custom camera by its parameters.</source>
        <translation>相机预设：P1、FC6310R、PSDK102S、IXM-RS150F、M3E、M3T、M30T、M3D、M3TD、M4E、M4T、M4D、M4TD，或按参数自定义相机。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="332"/>
        <source>Drone preset: P4RTK, M300, M350, M400, M3E, M4E, M4T, M3D, M3TD, M4D, M4TD, QUAD.</source>
        <translation>无人机预设：P4RTK、M300、M350、M400、M3E、M4E、M4T、M3D、M3TD、M4D、M4TD、QUAD。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="396"/>
        <source>Camera preset: P1, FC6310R, M3E, M3T, M30T, M3D, M3TD, M4E, M4T, M4D, M4TD (one camera), PSDK102S, IXM-RS150F (five lenses).</source>
        <translation>相机预设：P1、FC6310R、M3E、M3T、M30T、M3D、M3TD、M4E、M4T、M4D、M4TD（单相机），PSDK102S、IXM-RS150F（五镜头）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>Folder of photos (JPEG)</source>
        <translation>照片文件夹（JPEG）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="428"/>
        <source>A folder of JPEGs whose poses are scored: their EXIF GPS position and camera, and the gimbal angles and altitudes of the DJI XMP packet.</source>
        <translation>用于评分其位姿的 JPEG 照片文件夹：照片 EXIF 中的 GPS 位置和相机，以及 DJI XMP 数据包中的云台角度和高度。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>No-fly zones: polygons that no view, leg, take-off or landing enters, kept the safety margin away; per feature optional fields floor_m and ceiling_m (metres, measured as {no_fly_heights} says) close only the band between them (flights pass under or over it), ceiling_m alone from the ground up to it, neither the whole column (flights go around).</source>
        <translation>禁飞区：任何视角、航段、起飞或降落都不进入并保持安全距离的多边形；每个要素可选字段 floor_m 和 ceiling_m（米，按 {no_fly_heights} 所示起算）只封闭二者之间的高度带（航线从其下方或上方通过），仅有 ceiling_m 时从地面封闭至该高度，两者皆无时封闭整个空域柱（航线绕行）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="190"/>
        <source>What the no-fly zones&apos; floor_m and ceiling_m are measured from: ground (metres above the ground under the zone, as drone apps give heights; on uneven ground the band&apos;s floor is taken over the lowest ground and its ceiling over the highest) or datum (the vertical datum of the site&apos;s heights, e.g. AMSL altitudes of published airspace volumes).</source>
        <translation>禁飞区 floor_m 和 ceiling_m 的起算基准：ground（禁飞区下方地面以上的米数，与无人机应用给出高度的方式相同；地面起伏时，高度带的下限取自最低地面、上限取自最高地面）或 datum（场地高程的垂直基准，例如公布空域的海拔高度）。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Focus areas (polygons with optional t_h, gsd_m)</source>
        <translation>重点区域（多边形，可带 t_h、gsd_m 字段）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Focus area polygons: the points inside a feature get its t_h field as their reconstructability threshold and the views aimed at them its gsd_m field as their GSD (empty fields: the plan&apos;s); levels are reported per area too.</source>
        <translation>重点区域多边形：要素内的点以其 t_h 字段作为可重建性阈值，瞄准这些点的视点以其 gsd_m 字段作为地面采样距离（字段为空：使用规划的设置）；等级也按区域报告。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="473"/>
        <source>Existing missions (a supplementary flight)</source>
        <translation>已有任务（补充航线）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="473"/>
        <source>Mission files or folders of the flights already flown (any format ovp evaluate reads), or folders of their photos (JPEGs with EXIF GPS and DJI XMP): their photos count as views already taken, and the plan adds only the views that the points they leave below level I need, as missions of their own.</source>
        <translation>已飞航线的任务文件或文件夹（ovp evaluate 可读的任意格式），或其照片文件夹（带 EXIF GPS 和 DJI XMP 的 JPEG）：其照片作为已拍摄的视点，规划只添加这些照片未达到 I 级的点所需的视点，作为单独的任务。</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>Reseed rounds: drop every third view, add views again (0: none)</source>
        <translation>重播轮数：去掉每三个视点中的一个，再补充视点（0：不进行）</translation>
    </message>
    <message>
        <location filename="../core/options.py" line="253"/>
        <source>After the rounds, this many times: drop every third kept view, add views again where points fall short, then steps 1 and 2; kept when it ends with fewer views (0 = none: faster, more photos).</source>
        <translation>在各轮之后重复此次数：去掉保留视点中的每第三个，在点不足之处重新补充视点，再执行第 1 步和第 2 步；结果视点更少时才采用（0 = 不进行：更快，照片更多）。</translation>
    </message>
</context>
<context>
    <name>OvpPlugin</name>
    <message>
        <location filename="../ovp_plugin/plugin.py" line="88"/>
        <source>A Processing provider with the id &apos;ovp&apos; is already registered.</source>
        <translation>已注册 ID 为“ovp”的处理提供程序。</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/plugin.py" line="126"/>
        <source>Open the Processing toolbox at the OVP Planner algorithms</source>
        <translation>打开处理工具箱并显示 OVP Planner 算法</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/plugin.py" line="163"/>
        <source>&amp;OVP Planner</source>
        <translation>OVP 规划器(&amp;O)</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/plugin.py" line="258"/>
        <source>The Processing plugin is not enabled: enable it to use OVP Planner.</source>
        <translation>处理插件未启用：请启用它以使用 OVP Planner。</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/plugin.py" line="77"/>
        <source>OVP Planner algorithms are not loaded: {0}. Install command: {1}</source>
        <translation>OVP Planner 算法未加载：{0}。安装命令：{1}</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/plugin.py" line="107"/>
        <source>Plan a site…</source>
        <translation>规划场地…</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/plugin.py" line="107"/>
        <source>Plan the flights and missions of a site in one dialog</source>
        <translation>在一个对话框中规划场地的航线和任务</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/plugin.py" line="113"/>
        <source>Algorithms</source>
        <translation>算法</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/plugin.py" line="126"/>
        <source>Open in the Processing toolbox</source>
        <translation>在处理工具箱中打开</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/plugin.py" line="133"/>
        <source>Python dependencies…</source>
        <translation>Python 依赖…</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/plugin.py" line="133"/>
        <source>Check the Python packages OVP Planner needs and install missing ones</source>
        <translation>检查 OVP Planner 所需的 Python 包并安装缺少的包</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/plugin.py" line="207"/>
        <source>Every Python package OVP Planner uses is installed.</source>
        <translation>OVP Planner 使用的所有 Python 包均已安装。</translation>
    </message>
</context>
<context>
    <name>OvpProvider</name>
    <message>
        <location filename="../processing/provider.py" line="34"/>
        <source>OVP Planner: optimized views photogrammetry flight planning</source>
        <translation>OVP Planner：优化视角摄影测量航线规划</translation>
    </message>
    <message>
        <location filename="../processing/provider.py" line="56"/>
        <source>OVP Planner algorithms are not available: missing or unusable Python package(s) in QGIS&apos;s Python: {0}. Install them (pip) and restart QGIS.</source>
        <translation>OVP Planner 算法不可用：QGIS 的 Python 中缺少或无法使用以下 Python 包：{0}。请用 pip 安装后重启 QGIS。</translation>
    </message>
    <message>
        <location filename="../processing/models/__init__.py" line="94"/>
        <source>The model {0} cannot be loaded; it is skipped.</source>
        <translation>模型 {0} 无法加载，已跳过。</translation>
    </message>
</context>
<context>
    <name>PlanFlightsAlgorithm</name>
    <message>
        <location filename="../processing/algorithms/planflights.py" line="30"/>
        <source>Plan flights per drone</source>
        <translation>按无人机规划航线</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planflights.py" line="33"/>
        <source>Flights</source>
        <translation>航线</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planflights.py" line="115"/>
        <source>Cancelled: no outputs were written.</source>
        <translation>已取消：未写入任何输出。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planflights.py" line="43"/>
        <source>Plans the flights that take the optimised views of a site (OVP), per drone and per battery.

Site and view inputs: the same as in Plan optimised views (the site, the safety margin and minimum height above ground, the flight area FLIGHT_AREA and EXTENT_BUFFER, the camera, GSD or DISTANCE, OVERLAP, TH and the advanced view parameters); with several drones or ZONES the site is zoned first and each zone&apos;s views, tours and flights are planned on their own (advanced: WORKERS Dask worker processes, MEMORY_BUDGET). Flights stay inside the flight area.

Zones: DRONES zones balanced by flight time (each view costs its shot plus the leg to its nearest neighbour), one per drone; or your own zone polygons (ZONES), which must not overlap and must cover every view (DRONES is then not used). Each zone is split into sub-zones of at most SUBZONE_AREA m2 of building footprint.

Flights: in each sub-zone the views are grouped into consistent sweeps and ordered in tours from the take-off point; the tour is cut into flights that fit one battery (ENDURANCE_MIN less RESERVE_MIN, empty: the drone preset&apos;s), at SPEED (empty: the preset&apos;s cruise speed), shooting on the move: through each view at the speed whose motion blur in the camera&apos;s exposure (EXPOSURE_S, empty: the camera preset&apos;s) stays under half a pixel, hovering only where the turn to the view needs it; or, with SHOT_TIME, hovering SHOT_TIME s at every view. Every flight takes off vertically, climbs, transits to its first view, returns above the take-off point and lands; a leg that would enter the safe-flying zone becomes an up-and-over detour. Photos are also taken every PHOTO_INTERVAL s on survey legs. Each flight also fits one mission in every format: every autopilot item (take-off, gimbal, camera, delays, landing, long-leg splits) is counted against PX4&apos;s 500 items, and the drone&apos;s waypoint limit holds; consecutive waypoints stay at least 0.6 m apart (DJI refuses less than 0.5 m) and are never the same point. Drones are kept apart: each zone&apos;s flights stay the safety margin inside its borders with other zones (views near a border move inward by up to 1.5 x the margin), so the paths of two drones are at least 2 x the margin apart.

Take-off: TAKEOFF is a point layer with one point for all zones or one per zone (in zone order); a point must lie on the site, on open ground outside the safe-flying zone. Empty: one is chosen per zone.

Safety audit: before anything is written, every flight is sampled every 0.5 m and measured against the obstacles (the boxes, every DSM cell above the ground, the mesh); a sample closer than the margin, below the minimum height above ground or outside the flight area stops the run with an error. The log gives the audit in one line, the report its figures (safety).

Drones: P4RTK (Phantom 4 RTK), M300 (Matrice 300 RTK), M350 (Matrice 350 RTK), M400 (Matrice 400), M3E (Mavic 3 Enterprise), M4E, M4T (Matrice 4E, 4T), M3D, M3TD (Matrice 3D, 3TD, Dock 2), M4D, M4TD (Matrice 4D, 4TD, Dock 3), QUAD (a PX4/ArduPilot quadcopter) An empty CAMERA is the drone&apos;s own camera (M3E, M4E, ...; the P4RTK&apos;s FC6310R), else the P1 (M300, M350, M400).

Outputs, in the site&apos;s projected metre CRS: Zones (zone, area_m2, drone, subzones, flights) and Sub-zones (zone, subzone, label, area_m2, building_area_m2), polygons; Flights, LineStringZ with absolute heights (zone, subzone, flight, drone, length_m, time_min, views); Waypoints, PointZ (zone, flight, sequence, action: takeoff, climb, transit, detour, photo, return or land, heading_deg, pitch_deg, view_id, z_m); the optimised views, PointZ as in Plan optimised views; an optional JSON report (the view report plus zones[] with take-off point, length, time, images and flights per zone, safety: the audit, and site: the obstacle model). FLIGHT_COUNT is the number of flights.

Run time: the view planning takes most of it (about 30 s for the sample campus).</source>
        <translation>按无人机、按电池规划拍摄场地优化视角（OVP）的航线。

场地与视角输入：与“规划优化视角”相同（场地、安全距离与最低离地高度、飞行区域 FLIGHT_AREA 与 EXTENT_BUFFER、相机、GSD 或 DISTANCE、OVERLAP、TH 以及高级视角参数）；多架无人机或给定 ZONES 时，先划分分区，再分别规划各分区的视角、巡游顺序与航线（高级参数：WORKERS 为 Dask 工作进程数，MEMORY_BUDGET 为内存预算）。航线保持在飞行区域之内。

分区：按飞行时间均衡划分 DRONES 个分区（每个视角的耗时为拍照时间加到最近邻视角的航段），每架无人机一个；或使用自定义分区多边形（ZONES），它们不得重叠且必须覆盖所有视角（此时不使用 DRONES）。每个分区再划分为建筑占地面积不超过 SUBZONE_AREA 平方米的子分区。

航线：在每个子分区中，视角被分组为一致的扫掠，并从起飞点出发排成巡回路线；巡回路线按单块电池可飞时间（ENDURANCE_MIN 减去 RESERVE_MIN，留空：按无人机预设）切分为多条航线，飞行速度为 SPEED（留空：预设巡航速度），飞行中拍照：以使相机曝光时间（EXPOSURE_S，留空：相机预设值）内的运动模糊小于半个像素的速度经过每个视角，仅在转向该视角需要时悬停；给定 SHOT_TIME 时则每个视角悬停 SHOT_TIME 秒。每条航线垂直起飞、爬升、转场到第一个视角，返回起飞点上方并降落；会进入安全飞行区的航段改为上升越过的绕行。测量航段上还每隔 PHOTO_INTERVAL 秒拍照。每条航线在每种格式下都装入一个任务：所有自驾仪任务项（起飞、云台、相机、延时、降落、长航段分段）都计入 PX4 的 500 项上限，且不超过无人机的航点上限；相邻航点间距至少 0.6 米（DJI 拒绝小于 0.5 米的间距），且绝不重合。不同无人机相互隔开：每个分区的航线与其他分区边界保持安全边距（靠近边界的视角向内移动，最多 1.5 倍边距），因此两架无人机的路径至少相距 2 倍边距。

起飞：TAKEOFF 为点图层，所有分区共用一个点或每个分区一个点（按分区顺序）；点必须位于场地内、安全飞行区之外的空地上。留空：为每个分区自动选择。

安全审核：在写入任何内容之前，每条航线每隔 0.5 米采样一次，并与障碍物（盒体、DSM 中每个高于地面的像元、网格）比较；若有采样点距障碍物小于安全距离、低于最低离地高度或位于飞行区域之外，运行以错误终止。日志以一行给出审核结果，报告给出其各项数据（safety）。

无人机：P4RTK（Phantom 4 RTK）、M300（Matrice 300 RTK）、M350（Matrice 350 RTK）、M400（Matrice 400）、M3E（Mavic 3 Enterprise）、M4E、M4T（Matrice 4E、4T）、M3D、M3TD（Matrice 3D、3TD，机场 2）、M4D、M4TD（Matrice 4D、4TD，机场 3）、QUAD（PX4/ArduPilot 四旋翼）。CAMERA 留空时使用无人机自带的相机（M3E、M4E 等；P4RTK 为 FC6310R），否则为 P1（M300、M350、M400）。

输出，位于场地的投影米制坐标系：分区（zone、area_m2、drone、subzones、flights）与子分区（zone、subzone、label、area_m2、building_area_m2），多边形；航线，带绝对高度的 LineStringZ（zone、subzone、flight、drone、length_m、time_min、views）；航点，PointZ（zone、flight、sequence、action：takeoff、climb、transit、detour、photo、return 或 land，heading_deg、pitch_deg、view_id、z_m）；优化视角，PointZ，与“规划优化视角”相同；可选的 JSON 报告（视角报告加上 zones[]，含每个分区的起飞点、长度、时间、影像与航线；safety：安全审核；site：障碍物模型）。FLIGHT_COUNT 为航线数量。

运行时间：大部分用于视角规划（示例校园约 30 秒）。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planflights.py" line="99"/>
        <source>Supplementary flight: EXISTING is the folder of the missions already flown (any format ovp evaluate reads, e.g. the missions folder of an earlier run). Their photos count as views already taken in every point&apos;s reconstructability; the plan adds only the views that the points they leave below level I need, and its zones, flights and missions hold the new views only. The log and the report (supplement) give level I before (the existing photos alone) and after (both). When the existing photos leave nothing to add, the run stops with that message and writes nothing.</source>
        <translation>补充航线：EXISTING 为已飞任务的文件夹（ovp evaluate 可读的任意格式，例如先前运行的 missions 文件夹）。其照片作为已拍摄的视点计入每个点的可重建性；规划只添加这些照片未达到 I 级的点所需的视点，其分区、航线和任务只包含新视点。日志和报告（supplement）给出之前（仅已有照片）和之后（两者合计）的 I 级比例。已有照片无需补充时，运行以该消息停止且不写出任何内容。</translation>
    </message>
</context>
<context>
    <name>PlanSiteDialog</name>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="81"/>
        <source>OVP Planner: plan a site</source>
        <translation>OVP Planner：规划场地</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="109"/>
        <source>Site</source>
        <translation>场地</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="128"/>
        <source>3D models (*.obj *.ply *.glb *.gltf *.stl *.json);;CityJSON (*.json);;All files (*)</source>
        <translation>三维模型 (*.obj *.ply *.glb *.gltf *.stl *.json);;CityJSON (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="130"/>
        <source>Building footprints</source>
        <translation>建筑轮廓</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="131"/>
        <source>Height field (empty: detect)</source>
        <translation>高度字段（空：自动检测）</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="132"/>
        <source>DSM</source>
        <translation>数字表面模型（DSM）</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="133"/>
        <source>DTM</source>
        <translation>数字地形模型（DTM）</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="134"/>
        <source>Mesh or CityJSON file</source>
        <translation>网格或 CityJSON 文件</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="137"/>
        <source>Camera and views</source>
        <translation>相机与视点</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="142"/>
        <source>GSD (cm/px)</source>
        <translation>地面采样距离（厘米/像素）</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="143"/>
        <source>Distance (m)</source>
        <translation>距离（米）</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="161"/>
        <source>Camera</source>
        <translation>相机</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="166"/>
        <source>Drones and missions</source>
        <translation>无人机与任务</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="182"/>
        <source>(none: every format the drone can fly)</source>
        <translation>（不选：无人机支持的所有格式）</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="186"/>
        <source>Number of drones</source>
        <translation>无人机数量</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="187"/>
        <source>Drone</source>
        <translation>无人机</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="188"/>
        <source>Mission formats</source>
        <translation>任务格式</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="189"/>
        <source>Output folder</source>
        <translation>输出文件夹</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="203"/>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="204"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="205"/>
        <source>Advanced…</source>
        <translation>高级…</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="206"/>
        <source>Open the Processing dialog of every parameter, filled in from this form</source>
        <translation>打开包含全部参数的处理对话框，并填入此表单的值</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="275"/>
        <source>The OVP Planner algorithms are not loaded (see Plugins &gt; OVP Planner &gt; Python dependencies…).</source>
        <translation>OVP Planner 算法未加载（见 插件 &gt; OVP Planner &gt; Python 依赖…）。</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="278"/>
        <source>Give the site: building footprints, a DSM or a mesh / CityJSON file.</source>
        <translation>请给出场地：建筑轮廓、DSM 或网格 / CityJSON 文件。</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="281"/>
        <source>Choose an output folder.</source>
        <translation>请选择输出文件夹。</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="283"/>
        <source>The output folder {0} is a file; choose a folder.</source>
        <translation>输出文件夹 {0} 是一个文件；请选择文件夹。</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="307"/>
        <source>{0}: writing into {1}</source>
        <translation>{0}：写入 {1}</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="319"/>
        <source>Warning: </source>
        <translation>警告：</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="319"/>
        <source>Error: </source>
        <translation>错误：</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="324"/>
        <source>Cancelling…</source>
        <translation>正在取消…</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="337"/>
        <source>Cancelled: no outputs were written.</source>
        <translation>已取消：未写入任何输出。</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="341"/>
        <source>The run failed; nothing was loaded (see the messages above).</source>
        <translation>运行失败；未加载任何内容（见上方消息）。</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="374"/>
        <source>{0} does not load: {1}</source>
        <translation>{0} 无法加载：{1}</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="380"/>
        <source>The style of {0} failed: {1}</source>
        <translation>{0} 的样式应用失败：{1}</translation>
    </message>
    <message>
        <location filename="../ovp_plugin/dialog.py" line="386"/>
        <source>Done: {0} flights, {1} mission files in {2}.</source>
        <translation>完成：{0} 个架次，{1} 个任务文件，位于 {2}。</translation>
    </message>
</context>
<context>
    <name>PlanViewsAlgorithm</name>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="46"/>
        <source>Plan optimised views</source>
        <translation>规划优化视角</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="49"/>
        <source>Views</source>
        <translation>视角</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="59"/>
        <source>Plans optimised views for photographing a site (OVP): the fewest camera stations that keep every part of the rough model reconstructable.

Site inputs: the same as in Rough model and safe-flying zone (footprints with a height field, footprints with a DSM and DTM, a DSM alone, or a georeferenced mesh), with the same per-feature rule; the safety margin and minimum height above ground define the safe-flying zone that no view may enter, and no view lies outside the flight area (FLIGHT_AREA, or the area the data covers less the margin; from footprints alone, within EXTENT_BUFFER, empty: the viewing distance + margin + 1 m, of them).

Steps: model points are sampled on roofs, facades and the ground near the buildings (Poisson disk); each gets an initial view along its normal at the viewing distance, moved or tilted when it falls inside the safe-flying zone, above the maximum height, outside the gimbal range or behind an obstacle; the visibility of dense constraint points is ray-cast against the rough model; a two-step optimisation removes redundant views while every constraint point keeps a reconstructability h above TH (where the initial views reach it), then substitutes better neighbouring views.

Camera: a preset (P1: DJI Zenmuse P1 35 mm; FC6310R: Phantom 4 RTK; PSDK102S; IXM-RS150F; M3E: Mavic 3 Enterprise; M3T, M30T: Mavic 3T, Matrice 30T; M3D, M3TD: Matrice 3D, 3TD; M4E, M4T, M4D, M4TD: Matrice 4E, 4T, 4D, 4TD) or Custom, from the focal length, sensor size and image size of the advanced parameters (gimbal pitch -90 to 30 degrees). Empty: the P1.

GSD (m per pixel) sets the viewing distance; DISTANCE (m) overrides it. It must be larger than the safety margin. OVERLAP, between 0 and 1, sets the size of the sampling disk. DMAX is the farthest distance that counts (empty: twice the viewing distance). Advanced: spacing of the initial views as a fraction of the disk size, spacing of constraint and evaluation points, ground sampled around the buildings, highest view above the ground, memory the visibility may take (estimated before it is allocated), the optimiser&apos;s substitution step and its rounds (step 1 again after step 2, then step 2).

Coverage levels I-VI are measured on independent evaluation points, a separate random sample that the optimiser never saw: I is h &gt;= TH, II &gt;= 0.75 TH, III &gt;= 0.5 TH, IV &gt;= 0.25 TH, V h &gt; 0, VI no pair of views sees the point. The log gives the level tables overall and per surface (roof, facade, ground), on the evaluation points and on the optimiser&apos;s constraint points.

Outputs, PointZ with absolute heights in the site&apos;s projected metre CRS: Optimised views and Initial views (view_id, heading_deg clockwise from north, pitch_deg 0 at the horizon and -90 straight down, z_m, target: the model point aimed at); Model points and, optionally, Evaluation points (h, level, surface, building); an optional JSON report (counts, level tables, optimiser statistics, timings, the site&apos;s obstacle model). VIEW_COUNT is the number of optimised views, LEVEL_I_PERCENT the share of evaluation points at level I.

Run time: about 30 s for the sample campus (18 buildings, P1 at 1 cm GSD); it grows with the photographed surface and with a finer GSD or a higher overlap.</source>
        <translation>为拍摄场地规划优化视角（OVP）：用最少的相机站点使粗略模型的每个部分都可重建。

场地输入：与“粗略模型与安全飞行区”相同（带高度字段的建筑轮廓、建筑轮廓加 DSM 和 DTM、单独的 DSM，或经过地理配准的网格），逐要素规则也相同；安全距离和最低离地高度定义了任何视角都不得进入的安全飞行区，且任何视角都不会位于飞行区域之外（FLIGHT_AREA，或数据覆盖范围减去安全距离；仅有建筑轮廓时，为距轮廓 EXTENT_BUFFER 以内，留空：观测距离 + 安全距离 + 1 米）。

步骤：在屋顶、立面和建筑附近的地面上采样模型点（泊松圆盘）；每个模型点沿其法线在观测距离处得到一个初始视角，若该视角位于安全飞行区内、高于最大高度、超出云台范围或被遮挡，则移动或倾斜视角；对粗略模型进行光线投射，计算密集约束点的可见性；两步优化先删除冗余视角，同时保证每个约束点的可重建性 h 高于 TH（在初始视角能达到的范围内），再替换为更好的相邻视角。

相机：预设（P1：大疆禅思 P1 35 毫米；FC6310R：精灵 4 RTK；PSDK102S；IXM-RS150F；M3E：Mavic 3 行业版；M3T、M30T：Mavic 3T、Matrice 30T；M3D、M3TD：Matrice 3D、3TD；M4E、M4T、M4D、M4TD：Matrice 4E、4T、4D、4TD），或“Custom”（自定义），由高级参数中的焦距、传感器尺寸和图像尺寸确定（云台俯仰 -90 至 30 度）。留空：P1。

GSD（米/像素）决定观测距离；DISTANCE（米）会覆盖它。观测距离必须大于安全距离。OVERLAP 取 0 到 1 之间，决定采样圆盘的大小。DMAX 为计入的最远距离（留空：观测距离的两倍）。高级参数：初始视角间距（圆盘大小的比例）、约束点和评估点的间距、建筑周围采样的地面范围、视角离地最大高度、可见性计算可占用的内存（分配前估算）、优化器的替换步骤及其轮数（第 2 步之后再次执行第 1 步，然后再执行第 2 步）。

覆盖等级 I-VI 在独立的评估点上测量，这些点是优化器从未使用过的另一组随机样本：I 为 h &gt;= TH，II 为 &gt;= 0.75 TH，III 为 &gt;= 0.5 TH，IV 为 &gt;= 0.25 TH，V 为 h &gt; 0，VI 为没有任何一对视角看到该点。日志给出评估点和优化器约束点上的等级表，包括总体和按表面（屋顶、立面、地面）的统计。

输出均为 PointZ，采用场地的米制投影坐标参考系和绝对高程：优化视角和初始视角（view_id、自北顺时针的 heading_deg、pitch_deg（水平为 0，垂直向下为 -90）、z_m、target：所对准的模型点）；模型点以及可选的评估点（h、level、surface、building）；可选的 JSON 报告（数量、等级表、优化器统计、耗时、场地的障碍物模型）。VIEW_COUNT 为优化视角数量，LEVEL_I_PERCENT 为评估点中 I 级所占百分比。

运行时间：示例校园（18 栋建筑，P1，1 厘米 GSD）约 30 秒；随拍摄表面增大、GSD 变细或重叠度提高而增加。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="123"/>
        <source>Number of optimised views</source>
        <translation>优化视角数量</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="114"/>
        <source>Optimised views</source>
        <translation>优化视角</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="114"/>
        <source>Initial views</source>
        <translation>初始视角</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="114"/>
        <source>Model points</source>
        <translation>模型点</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="114"/>
        <source>Evaluation points</source>
        <translation>评估点</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="120"/>
        <source>Report</source>
        <translation>报告</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="120"/>
        <source>JSON files (*.json)</source>
        <translation>JSON 文件 (*.json)</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="124"/>
        <source>Evaluation points at level I (%)</source>
        <translation>I 级评估点比例（%）</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="128"/>
        <source>Cancelled: no outputs were written.</source>
        <translation>已取消：未写入任何输出。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="181"/>
        <source>{0} optimised views of {1} initial views ({2}, GSD {3} cm at {4} m).</source>
        <translation>{1} 个初始视角中保留 {0} 个优化视角（{2}，{4} 米处 GSD 为 {3} 厘米）。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="188"/>
        <source>{0} of {1} constraint points cannot be reconstructed even by all initial views; the optimiser ignored them.</source>
        <translation>{1} 个约束点中有 {0} 个即使使用全部初始视角也无法重建；优化器已忽略这些点。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="194"/>
        <source>Coverage levels on {0} independent evaluation points (level I: h &gt;= {1}):</source>
        <translation>{0} 个独立评估点上的覆盖等级（I 级：h &gt;= {1}）：</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="200"/>
        <source>Levels on the optimiser&apos;s {0} constraint points:</source>
        <translation>优化器 {0} 个约束点上的等级：</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="204"/>
        <source>Timings (s): {0}.</source>
        <translation>耗时（秒）：{0}。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/planviews.py" line="105"/>
        <source>Focus areas: FOCUS is a polygon layer whose features may have a t_h field (the reconstructability threshold of the points inside) and a gsd_m field (the GSD of the views aimed at them); empty fields and everything outside keep TH and GSD. The report gives each area&apos;s level table at its own t_h (focus).</source>
        <translation>重点区域：FOCUS 为多边形图层，其要素可带 t_h 字段（区域内点的可重建性阈值）和 gsd_m 字段（瞄准这些点的视点的地面采样距离）；字段为空及区域之外使用 TH 和 GSD。报告给出每个区域在其自身 t_h 下的等级表（focus）。</translation>
    </message>
</context>
<context>
    <name>RoughModelAlgorithm</name>
    <message>
        <location filename="../processing/algorithms/roughmodel.py" line="38"/>
        <source>Rough model and safe-flying zone</source>
        <translation>粗略模型与安全飞行区</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/roughmodel.py" line="41"/>
        <source>Site</source>
        <translation>场地</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/roughmodel.py" line="112"/>
        <source>Number of buildings</source>
        <translation>建筑物数量</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/roughmodel.py" line="93"/>
        <source>Buildings</source>
        <translation>建筑物</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/roughmodel.py" line="98"/>
        <source>Safe-flying zone</source>
        <translation>安全飞行区</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/roughmodel.py" line="103"/>
        <source>Rough model mesh</source>
        <translation>粗略模型网格</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/roughmodel.py" line="103"/>
        <source>PLY files (*.ply)</source>
        <translation>PLY 文件 (*.ply)</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/roughmodel.py" line="116"/>
        <source>Cancelled: no outputs were written.</source>
        <translation>已取消：未写入任何输出。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/roughmodel.py" line="149"/>
        <source>Mesh written in local coordinates: add the origin {0}, {1}, {2} of {3}.</source>
        <translation>网格以局部坐标写出：请加上 {3} 中的原点 {0}, {1}, {2}。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/roughmodel.py" line="50"/>
        <source>Builds the rough model of a site (paper section 3.1) and its safe-flying zone (section 3.2), the volume a flight must stay out of.

Inputs, one of: footprint polygons with a height field (boxes); footprints with a DSM and optionally a DTM (roof heights and ground from the rasters; with Tiers, footprints whose roof has several clear levels become stacked boxes); a DSM alone (a height-field surface whose elevated areas become objects); or a mesh (OBJ, PLY, GLB/glTF, STL) georeferenced by a CRS and an origin X,Y,Z, or by a ContextCapture metadata.xml; or a CityJSON file (1.0, 1.1, 2.0: its LoD1/LoD2 buildings as a mesh or as one box per building part up to its highest vertex, the ground from their lowest vertices or the DTM; CITYJSON_CRS when the file names no CRS). Footprints, a mesh and CityJSON cannot be combined.

Heights, feature by feature: each footprint takes the first usable value of the height field, then the common height fields (height, building:height, ...), then the storey fields (building:levels, levels, ...) times the storey height, then the default height; &quot;3;4&quot; gives the larger.

Per-feature rule: a footprint without a usable polygon is skipped; a footprint whose height cannot be found (missing or non-positive attribute, or too few valid DSM cells) gets the default height when one is given and is skipped otherwise; invalid rings are repaired. Each case is reported as a warning with a count and the first feature ids. An empty layer, a layer without CRS, no height at all or rasters that miss the footprints stop the algorithm with an error.

Obstacles and flight area: flights keep the safety margin from more than the rough model: every DSM cell above the ground (trees, masts, buildings missing from the footprints) and the mesh are obstacles too. They stay inside the area the data covers (the DSM&apos;s cells, the mesh&apos;s footprint or, from footprints alone, the footprints buffered by EXTENT_BUFFER; empty: the viewing distance + margin + 1 m, here that of the P1 at 1 cm GSD) less the margin, or inside FLIGHT_AREA, your polygons in any CRS. Where FLIGHT_AREA reaches beyond the data, flights keep the minimum height above ground above the highest known obstacle within 50 m. The log warns of what is unknown.

Outputs: Buildings (footprints with feature_id, the input feature id or an object id, height_m above ground, ground_m and top_m in the vertical datum of the inputs, tiers, source); Safe-flying zone (plan polygons with building, bottom_m, top_m, margin_m, margin_v_m: the model dilated by the margin, plus everything below the minimum height above ground; the DSM or mesh obstacles in 5 m bands of height, with an empty building); both in the site&apos;s projected metre CRS (the input&apos;s, or its UTM zone). Mesh (optional): the rough model as PLY in local coordinates; the log gives the origin to add.</source>
        <translation>构建场地的粗略模型（论文第 3.1 节）及其安全飞行区（第 3.2 节），即航线必须避开的空间。

输入（任选其一）：带高度字段的建筑轮廓多边形（盒体）；建筑轮廓加 DSM 及可选的 DTM（屋顶高度与地面取自栅格；启用“分层”时，屋顶有多个明显高度层的轮廓会生成叠置的盒体）；单独的 DSM（高度场表面，高出地面的区域成为对象）；或网格（OBJ、PLY、GLB/glTF、STL），通过坐标参考系和原点 X,Y,Z 或 ContextCapture 的 metadata.xml 进行地理配准；或 CityJSON 文件（1.0、1.1、2.0：其 LoD1/LoD2 建筑作为网格，或每个建筑部件一个高至其最高顶点的盒体；地面取各建筑的最低顶点或 DTM；文件未注明坐标参考系时使用 CITYJSON_CRS）。建筑轮廓、网格与 CityJSON 不能同时使用。

逐要素确定高度：每个建筑轮廓依次取高度字段、常见高度字段（height、building:height 等）、楼层字段（building:levels、levels 等）乘以层高、默认高度中第一个可用的值；“3;4”取较大者。

逐要素规则：没有可用多边形的轮廓会被跳过；找不到高度的轮廓（属性缺失或非正值，或有效 DSM 像元过少）在给定默认高度时使用默认高度，否则跳过；无效的环会被修复。每种情况都以警告形式报告数量及前几个要素 ID。图层为空、图层没有坐标参考系、完全没有高度或栅格未覆盖建筑轮廓时，算法以错误终止。

障碍物与飞行区域：航线与之保持安全距离的不只是粗略模型：DSM 中每个高于地面的像元（树木、桅杆、建筑轮廓中缺失的建筑）以及网格同样是障碍物。航线保持在数据覆盖范围（DSM 的像元、网格的平面范围，或仅有建筑轮廓时，按 EXTENT_BUFFER 缓冲后的建筑轮廓；留空：观测距离 + 安全距离 + 1 米，此处为 P1 在 1 厘米 GSD 下的观测距离）减去安全距离之内，或保持在 FLIGHT_AREA（任意坐标系下的自定义多边形）之内。FLIGHT_AREA 超出数据范围之处，航线在 50 米内已知最高障碍物之上保持最低离地高度。日志会警告哪些信息未知。

输出：建筑物（轮廓，含 feature_id（输入要素 ID 或对象 ID）、离地高度 height_m、输入高程基准下的 ground_m 和 top_m、tiers、source）；安全飞行区（平面多边形，含 building、bottom_m、top_m、margin_m、margin_v_m：按安全距离膨胀后的模型，加上低于最低离地飞行高度的全部空间；DSM 或网格障碍物按 5 米高度分段，building 为空）；两者均采用场地的米制投影坐标参考系（输入本身的，或其 UTM 分带）。网格（可选）：以局部坐标写出的 PLY 粗略模型；日志给出需加上的原点。</translation>
    </message>
</context>
<context>
    <name>SiteParameters</name>
    <message>
        <location filename="../processing/site_params.py" line="286"/>
        <source>{0} model with {1} buildings, heights {2}-{3} m (median {4} m).</source>
        <translation>{0} 模型，含 {1} 栋建筑，高度 {2}-{3} 米（中位数 {4} 米）。</translation>
    </message>
    <message>
        <location filename="../processing/site_params.py" line="292"/>
        <source>{0} model without buildings.</source>
        <translation>{0} 模型，无建筑。</translation>
    </message>
    <message>
        <location filename="../processing/site_params.py" line="115"/>
        <source>No-fly zones (NO_FLY, optional): a polygon layer in any CRS. No view, leg, take-off or landing enters a zone or comes closer than MARGIN to it. Per feature, the optional fields floor_m and ceiling_m (metres) close only the band between them, with MARGIN_VERTICAL below and above it (flights pass under or over it); ceiling_m alone closes it from the ground up; neither closes the whole column (flights go around it). NO_FLY_HEIGHTS says what the heights are measured from: ground (default: metres above the ground under the zone, as drone apps give heights) or datum (the vertical datum of the site&apos;s heights, e.g. AMSL). Example: a layer with one strip polygon and no fields keeps every flight out of the strip. A TAKEOFF point in a zone is an error; the report&apos;s no_fly entry lists the evaluation points that only views in a zone could have brought to level I.</source>
        <translation>禁飞区（NO_FLY，可选）：任意坐标系的多边形图层。任何视角、航段、起飞或降落都不进入禁飞区，也不靠近到 MARGIN 以内。每个要素的可选字段 floor_m 和 ceiling_m（米）只封闭二者之间的高度带，其下方和上方另加 MARGIN_VERTICAL（航线从其下方或上方通过）；仅有 ceiling_m 时从地面封闭至该高度；两者皆无时封闭整个空域柱（航线绕行）。NO_FLY_HEIGHTS 指定高度的起算基准：ground（默认：禁飞区下方地面以上的米数，与无人机应用给出高度的方式相同）或 datum（场地高程的垂直基准，例如海拔）。示例：一个只含一条带状多边形、没有字段的图层使所有航线都避开该带。起飞点 TAKEOFF 位于禁飞区内会报错；报告的 no_fly 条目列出只有禁飞区内的视角才能使其达到 I 级的评估点。</translation>
    </message>
</context>
<context>
    <name>TrajectoriesAlgorithm</name>
    <message>
        <location filename="../processing/algorithms/trajectories.py" line="34"/>
        <source>Plan trajectories for views</source>
        <translation>规划视角航线</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/trajectories.py" line="37"/>
        <source>Flights</source>
        <translation>航线</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/trajectories.py" line="105"/>
        <source>Views (points with heading_deg and pitch_deg)</source>
        <translation>视角（带 heading_deg 和 pitch_deg 的点）</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/trajectories.py" line="112"/>
        <source>Zones (polygons, e.g. from Zones and sub-zones; empty: automatic)</source>
        <translation>分区（多边形，例如来自“无人机分区与子分区”；留空：自动）</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/trajectories.py" line="120"/>
        <source>Cancelled: no outputs were written.</source>
        <translation>已取消：未写入任何输出。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/trajectories.py" line="144"/>
        <source>{0} views to fly.</source>
        <translation>需飞行 {0} 个视角。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/trajectories.py" line="47"/>
        <source>Plans the flights that take given views (OVP), per zone and per battery, without planning views: the views are flown as they are.

Site inputs: the same as in Rough model and safe-flying zone; the flights avoid its safe-flying zone (the safety margin and minimum height above ground) and stay inside the flight area (FLIGHT_AREA, or the area the data covers less the margin; from footprints alone, within EXTENT_BUFFER of them, empty: the viewing distance + margin + 1 m, where the viewing distance is that of the P1 at 1 cm GSD or, when a view lies farther from the footprints, that view&apos;s).

VIEWS: the Optimised views layer of Plan optimised views or Plan flights per drone (points with Z, the absolute height, or a z_m field; heading_deg clockwise from north; pitch_deg, negative down; view_id, kept in the waypoints), in any CRS.

Zones: ZONES, polygons that must not overlap and must cover every view, such as the Zones of Zones and sub-zones for drones or your own (DRONES is then not used); empty: DRONES zones balanced by flight time, as in Plan flights per drone. Each zone is split into sub-zones of at most SUBZONE_AREA m2 of building footprint.

Flights: in each sub-zone the views are grouped into consistent sweeps and ordered in tours from the take-off point; the tour is cut into flights that fit one battery (ENDURANCE_MIN less RESERVE_MIN, empty: the drone preset&apos;s), at SPEED (empty: the preset&apos;s cruise speed), hovering SHOT_TIME s (empty: 2 s) at every view: this algorithm knows no camera and so no GSD, so it does not shoot on the move and EXPOSURE_S is not used (Plan flights per drone and the full pipeline shoot on the move). Every flight takes off vertically, climbs, transits to its first view, returns above the take-off point and lands; a leg that would enter the safe-flying zone becomes an up-and-over detour. Photos are also taken every PHOTO_INTERVAL s on survey legs. Each flight also fits one mission in every format: every autopilot item (take-off, gimbal, camera, delays, landing, long-leg splits) is counted against PX4&apos;s 500 items, and the drone&apos;s waypoint limit holds; consecutive waypoints stay at least 0.6 m apart (DJI refuses less than 0.5 m) and are never the same point. Drones are kept apart: each zone&apos;s flights stay the safety margin inside its borders with other zones (views near a border move inward by up to 1.5 x the margin), so the paths of two drones are at least 2 x the margin apart.

Take-off: TAKEOFF is a point layer with one point for all zones or one per zone (in zone order); a point must lie on the site, on open ground outside the safe-flying zone. Empty: one is chosen per zone.

Safety audit: before anything is written, every flight is sampled every 0.5 m and measured against the obstacles (the boxes, every DSM cell above the ground, the mesh); a sample closer than the margin, below the minimum height above ground or outside the flight area stops the run with an error. The log gives the audit in one line, the report its figures (safety).

Drones: P4RTK (Phantom 4 RTK), M300 (Matrice 300 RTK), M350 (Matrice 350 RTK), M400 (Matrice 400), M3E (Mavic 3 Enterprise), M4E, M4T (Matrice 4E, 4T), M3D, M3TD (Matrice 3D, 3TD, Dock 2), M4D, M4TD (Matrice 4D, 4TD, Dock 3), QUAD (a PX4/ArduPilot quadcopter).

Outputs, in the site&apos;s projected metre CRS: Flights, LineStringZ with absolute heights (zone, subzone, flight, drone, length_m, time_min, views); Waypoints, PointZ (zone, flight, sequence, action: takeoff, climb, transit, detour, photo, return or land, heading_deg, pitch_deg, view_id: the view&apos;s view_id or -1, z_m), the input of Export missions; an optional JSON report (zones[] with take-off point, length, time, images and flights per zone, the separation between drones, safety: the audit, site: the obstacle model, timings). FLIGHT_COUNT is the number of flights.</source>
        <translation>按分区、按电池规划拍摄给定视角（OVP）的航线，不规划视角：视角按原样飞行。

场地输入：与“粗略模型与安全飞行区”相同；航线避开其安全飞行区（安全距离与最低离地高度），并保持在飞行区域之内（FLIGHT_AREA，或数据覆盖范围减去安全距离；仅有建筑轮廓时，为距轮廓 EXTENT_BUFFER 以内，留空：观测距离 + 安全距离 + 1 米，其中观测距离为 P1 在 1 厘米 GSD 下的观测距离，若有视角离建筑轮廓更远，则为该视角的距离）。

VIEWS：“规划优化视角”或“按无人机规划航线”的优化视角图层（带 Z 的点，Z 为绝对高度，或带 z_m 字段；heading_deg 自正北顺时针；pitch_deg，向下为负；view_id，保留在航点中），可为任意坐标系。

分区：ZONES，不得重叠且必须覆盖所有视角的多边形，例如“无人机分区与子分区”的分区或自定义分区（此时不使用 DRONES）；留空：按飞行时间均衡划分 DRONES 个分区，与“按无人机规划航线”相同。每个分区再划分为建筑占地面积不超过 SUBZONE_AREA 平方米的子分区。

航线：在每个子分区中，视角被分组为一致的扫掠，并从起飞点出发排成巡回路线；巡回路线按单块电池可飞时间（ENDURANCE_MIN 减去 RESERVE_MIN，留空：按无人机预设）切分为多条航线，飞行速度为 SPEED（留空：预设巡航速度），每个视角悬停 SHOT_TIME 秒（留空：2 秒）：本算法不知道相机，因而不知道 GSD，所以不在飞行中拍照，也不使用 EXPOSURE_S（“按无人机规划航线”和完整流程在飞行中拍照）。每条航线垂直起飞、爬升、转场到第一个视角，返回起飞点上方并降落；会进入安全飞行区的航段改为上升越过的绕行。测量航段上还每隔 PHOTO_INTERVAL 秒拍照。每条航线在每种格式下都装入一个任务：所有自驾仪任务项（起飞、云台、相机、延时、降落、长航段分段）都计入 PX4 的 500 项上限，且不超过无人机的航点上限；相邻航点间距至少 0.6 米（DJI 拒绝小于 0.5 米的间距），且绝不重合。不同无人机相互隔开：每个分区的航线与其他分区边界保持安全边距（靠近边界的视角向内移动，最多 1.5 倍边距），因此两架无人机的路径至少相距 2 倍边距。

起飞：TAKEOFF 为点图层，所有分区共用一个点或每个分区一个点（按分区顺序）；点必须位于场地内、安全飞行区之外的空地上。留空：为每个分区自动选择。

安全审核：在写入任何内容之前，每条航线每隔 0.5 米采样一次，并与障碍物（盒体、DSM 中每个高于地面的像元、网格）比较；若有采样点距障碍物小于安全距离、低于最低离地高度或位于飞行区域之外，运行以错误终止。日志以一行给出审核结果，报告给出其各项数据（safety）。

无人机：P4RTK（Phantom 4 RTK）、M300（Matrice 300 RTK）、M350（Matrice 350 RTK）、M400（Matrice 400）、M3E（Mavic 3 Enterprise）、M4E、M4T（Matrice 4E、4T）、M3D、M3TD（Matrice 3D、3TD，机场 2）、M4D、M4TD（Matrice 4D、4TD，机场 3）、QUAD（PX4/ArduPilot 四旋翼）。

输出，位于场地的投影米制坐标系：航线，带绝对高度的 LineStringZ（zone、subzone、flight、drone、length_m、time_min、views）；航点，PointZ（zone、flight、sequence、action：takeoff、climb、transit、detour、photo、return 或 land，heading_deg、pitch_deg、view_id：视角的 view_id 或 -1，z_m），即“导出任务”的输入；可选的 JSON 报告（zones[]，含每个分区的起飞点、长度、时间、影像与航线，无人机之间的间距，safety：安全审核，site：障碍物模型，耗时）。FLIGHT_COUNT 为航线数量。</translation>
    </message>
</context>
<context>
    <name>ZonesAlgorithm</name>
    <message>
        <location filename="../processing/algorithms/zones.py" line="103"/>
        <source>Zones and sub-zones for drones</source>
        <translation>无人机分区与子分区</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/zones.py" line="106"/>
        <source>Flights</source>
        <translation>航线</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/zones.py" line="116"/>
        <source>Splits a site into one zone per drone and each zone into sub-zones, for the optimised views of Plan optimised views (OVP). The zones are the ones Plan flights per drone would make; give them to Plan trajectories as its zones.

Site inputs: the same as in Rough model and safe-flying zone. The site gives the extent that the zones partition and the building footprints that size the sub-zones; FLIGHT_AREA does not change the zones (the flights in them stay inside it).

VIEWS: the Optimised views layer of Plan optimised views or Plan flights per drone (points with Z, the absolute height, or a z_m field; heading_deg clockwise from north; pitch_deg, negative down), in any CRS.

Zones: DRONES zones balanced by flight time, one per drone (each view costs its shot, SHOT_TIME s, plus the leg to its nearest neighbour at SPEED, empty: the DRONE preset&apos;s cruise speed); where the views are dense the zones are small. As the drones fly at the same time, a cut between zones goes, within a small loss of balance, where fewest views lie within the safety margin of it. A view outside the site grows the site by the views&apos; hull. Or ZONES, your own polygons, which must not overlap and must cover every view (DRONES is then not used). Each zone is split into sub-zones of at most SUBZONE_AREA m2 of building footprint.

Drones: P4RTK (Phantom 4 RTK), M300 (Matrice 300 RTK), M350 (Matrice 350 RTK), M400 (Matrice 400), M3E (Mavic 3 Enterprise), M4E, M4T (Matrice 4E, 4T), M3D, M3TD (Matrice 3D, 3TD, Dock 2), M4D, M4TD (Matrice 4D, 4TD, Dock 3), QUAD (a PX4/ArduPilot quadcopter).

Outputs, in the site&apos;s projected metre CRS: Zones (zone, area_m2, drone, subzones, flights: 0 as no flights are planned here, views, work_min, building_area_m2) and Sub-zones (zone, subzone, label, area_m2, building_area_m2, views, work_min), polygons that do not overlap; Views with zones, PointZ: the views with view_id, heading_deg, pitch_deg, z_m and target as read, plus zone and subzone. ZONE_COUNT is the number of zones.</source>
        <translation>为“规划优化视角”（OVP）得到的优化视角，将场地划分为每架无人机一个分区，并把每个分区划分为子分区。这些分区与“按无人机规划航线”所生成的相同；可将其作为分区交给“规划视角航线”。

场地输入：与“粗略模型与安全飞行区”相同。场地给出分区所划分的范围，以及决定子分区大小的建筑占地；FLIGHT_AREA 不改变分区（分区内的航线保持在其内）。

VIEWS：“规划优化视角”或“按无人机规划航线”的优化视角图层（带 Z 的点，Z 为绝对高度，或带 z_m 字段；heading_deg 自正北顺时针；pitch_deg，向下为负），可为任意坐标系。

分区：按飞行时间均衡划分 DRONES 个分区，每架无人机一个（每个视角的耗时为拍照时间 SHOT_TIME 秒，加上以 SPEED 飞到最近邻视角的航段，SPEED 留空：按 DRONE 预设的巡航速度）；视角密集处分区较小。由于各无人机同时飞行，分区之间的切线在略微牺牲均衡的前提下，放在安全距离内视角最少的位置。场地外的视角会以视角的凸包扩大场地。或使用 ZONES，即自定义多边形，它们不得重叠且必须覆盖所有视角（此时不使用 DRONES）。每个分区再划分为建筑占地面积不超过 SUBZONE_AREA 平方米的子分区。

无人机：P4RTK（Phantom 4 RTK）、M300（Matrice 300 RTK）、M350（Matrice 350 RTK）、M400（Matrice 400）、M3E（Mavic 3 Enterprise）、M4E、M4T（Matrice 4E、4T）、M3D、M3TD（Matrice 3D、3TD，机场 2）、M4D、M4TD（Matrice 4D、4TD，机场 3）、QUAD（PX4/ArduPilot 四旋翼）。

输出，位于场地的投影米制坐标系：分区（zone、area_m2、drone、subzones、flights：0，此处未规划航线、views、work_min、building_area_m2）与子分区（zone、subzone、label、area_m2、building_area_m2、views、work_min），互不重叠的多边形；带分区的视角，PointZ：读入的视角及其 view_id、heading_deg、pitch_deg、z_m 和 target，另加 zone 与 subzone。ZONE_COUNT 为分区数量。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/zones.py" line="150"/>
        <source>Views (points with heading_deg and pitch_deg)</source>
        <translation>视角（带 heading_deg 和 pitch_deg 的点）</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/zones.py" line="155"/>
        <source>Views with zones</source>
        <translation>带分区的视角</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/zones.py" line="156"/>
        <source>Number of zones</source>
        <translation>分区数量</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/zones.py" line="160"/>
        <source>Cancelled: no outputs were written.</source>
        <translation>已取消：未写入任何输出。</translation>
    </message>
    <message>
        <location filename="../processing/algorithms/zones.py" line="182"/>
        <source>Zone {0}: {1} m2, {2} views, {3} min of flight for the views, {4} sub-zones.</source>
        <translation>分区 {0}：{1} 平方米，{2} 个视角，视角飞行 {3} 分钟，{4} 个子分区。</translation>
    </message>
</context>
</TS>
