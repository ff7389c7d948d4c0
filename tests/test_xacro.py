"""crosscheck.verify.xacro: $(find pkg) in the file's package, beside it and under --package-path, xacro
arguments, legacy tags, errors as one line; and a description as data: what it may evaluate and read,
each refusal named (the expansions of real files are held byte for byte in test_xacro_expansions.py)."""
from __future__ import annotations

from pathlib import Path

import pytest
import rtbdata

from crosscheck import urdf as ur
from crosscheck.verify import xacro as xc

KUKA = Path(rtbdata.__file__).parent / "xacro" / "kuka_description"

MACRO = """<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="arm" params="prefix length">
    <link name="${prefix}base"/><link name="${prefix}tip"/>
    <joint name="${prefix}j" type="revolute"><parent link="${prefix}base"/><child link="${prefix}tip"/>
      <origin xyz="0 0 ${length}"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="0" velocity="0"/></joint>
  </xacro:macro>
</robot>
"""
TOP = """<?xml version="1.0"?>
<robot name="demo" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="length" default="0.5"/>
  <xacro:include filename="$(find {package})/urdf/macro.xacro"/>
  <xacro:arm prefix="" length="$(arg length)"/>
</robot>
"""


def _package(root: Path, folder: str, declared: str | None = None) -> Path:
    pkg = root / folder
    (pkg / "urdf").mkdir(parents=True)
    (pkg / "urdf" / "macro.xacro").write_text(MACRO, encoding="utf-8")
    if declared is not None:
        (pkg / "package.xml").write_text(f"<package><name>{declared}</name></package>", encoding="utf-8")
    return pkg


def _top(folder: Path, package: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    p = folder / "demo.xacro"
    p.write_text(TOP.format(package=package), encoding="utf-8")
    return p


def _length_mm(urdf_text: str) -> float:
    return float(ur.read_urdf(urdf_text).joints[0].origin[2, 3])


def test_find_beside_the_file_by_package_xml_and_by_folder_name(tmp_path):
    _package(tmp_path, "arm_support")                                   # by folder name
    e = xc.expand(_top(tmp_path / "arm_support" / "launch", "arm_support"))
    assert e.packages == {"arm_support": str(tmp_path / "arm_support")} and _length_mm(e.urdf) == 500.0
    _package(tmp_path, "weird_folder", declared="declared_pkg")         # by package.xml
    assert xc.expand(_top(tmp_path / "x", "declared_pkg")).packages["declared_pkg"] == str(tmp_path / "weird_folder")


def test_ros_industrial_suffixes_match_either_way(tmp_path):
    _package(tmp_path, "kr9")                                            # rtb-data style: kuka_kr6 for kuka_kr6_support
    assert xc.find_package("kr9_support", tmp_path / "sub") == tmp_path / "kr9"
    _package(tmp_path, "abb9_description")                               # and abb_irb140_description for abb_irb140
    assert xc.find_package("abb9", tmp_path) == tmp_path / "abb9_description"
    assert xc.find_package("nothing_like_it", tmp_path) is None


def test_package_path_and_xacro_args(tmp_path):
    _package(tmp_path / "elsewhere", "far_pkg")
    top = _top(tmp_path / "here", "far_pkg")
    with pytest.raises(xc.XacroError, match=r"\$\(find far_pkg\): no folder named 'far_pkg'"):
        xc.expand(top)
    e = xc.expand(top, {"length": "0.25"}, package_paths=[tmp_path / "elsewhere"])
    assert _length_mm(e.urdf) == 250.0
    assert xc.parse_xacro_args(["length:=0.25", "x:=a:=b"]) == {"length": "0.25", "x": "a:=b"}
    for bad in ("length=1", ":=1", "1x:=2"):
        with pytest.raises(ValueError, match="xacro argument"):
            xc.parse_xacro_args([bad])


def test_legacy_unprefixed_property_of_rtb_kr210_is_read_and_noted():
    e = xc.expand(KUKA / "kuka_kr210/urdf/kr210l150.xacro")
    assert e.notes == ("legacy xacro tag <property> read as <xacro:property> (2×): ROS 1's xacro accepted it, "
                       "xacro 2 does not",)
    assert "joint_a6" in e.urdf


def test_no_package_map_leaks_from_one_file_to_the_next(tmp_path):
    _package(tmp_path / "one", "leak_pkg")
    xc.expand(_top(tmp_path / "one" / "a", "leak_pkg"))
    with pytest.raises(xc.XacroError, match="leak_pkg"):
        xc.expand(_top(tmp_path / "two" / "b", "leak_pkg"))


def test_expansion_errors_are_one_line(tmp_path):
    bad = tmp_path / "bad.xacro"
    bad.write_text('<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="${undefined_thing}"/></robot>',
                   encoding="utf-8")
    with pytest.raises(xc.XacroError) as exc:
        xc.expand(bad)
    assert "undefined_thing" in str(exc.value) and "\n" not in str(exc.value)
    with pytest.raises(xc.XacroError, match="no such file"):
        xc.expand(tmp_path / "none.xacro")


def test_expand_text_from_a_folder(tmp_path):
    _package(tmp_path, "text_pkg")
    e = xc.expand_text(TOP.format(package="text_pkg"), tmp_path)
    assert _length_mm(e.urdf) == 500.0


def test_expand_text_is_read_as_a_file_in_the_current_folder_by_default_with_its_arguments(tmp_path, monkeypatch):
    (tmp_path / "urdf").mkdir()
    (tmp_path / "urdf" / "macro.xacro").write_text(MACRO, encoding="utf-8")
    text = TOP.replace("$(find {package})/urdf/macro.xacro", "urdf/macro.xacro")
    monkeypatch.chdir(tmp_path)
    assert _length_mm(xc.expand_text(text).urdf) == 500.0
    assert _length_mm(xc.expand_text(text, tmp_path, {"length": "0.25"}).urdf) == 250.0
    with pytest.raises(TypeError) as exc:
        xc.expand_text(text.encode("utf-8"))
    assert str(exc.value) == "text must be a str, got bytes"


def test_the_packages_a_text_uses_are_each_named_once_in_order():
    text = '<a f="$(find b_pkg)/x"/><a f="$(find  a_pkg )/y"/><a f="$(find b_pkg)/z"/>'
    assert xc.packages_used(text) == ["a_pkg", "b_pkg"]
    assert xc.packages_used(TOP.replace("$(find {package})", "urdf")) == []


# -- a description is data: what it may evaluate and read ------------------------------------------

HEAD = '<?xml version="1.0"?>\n<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'


def _write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def _link_names(urdf_text: str) -> list[str]:
    import xml.etree.ElementTree as ET
    return [e.get("name") for e in ET.fromstring(urdf_text).iter("link")]


def test_xacros_own_constructs_expand_as_xacro_does(tmp_path):
    pkg = tmp_path / "pkg"
    _write(pkg / "package.xml", "<package><name>pkg</name></package>")
    _write(pkg / "config" / "data.yaml", "a: 2\nangle: !degrees 90\nnested: {k: v}\nlist: [1, 2]\n")
    _write(pkg / "urdf" / "inc.xacro", HEAD + '<xacro:property name="w" value="3"/></robot>')
    top = _write(pkg / "urdf" / "top.xacro", HEAD + """
  <xacro:include filename="inc.xacro" ns="inc"/>
  <xacro:property name="y" value="${xacro.load_yaml('$(find pkg)/config/data.yaml')}"/>
  <xacro:arg name="scale" default="2"/>
  <xacro:macro name="m" params="name n:=1 *block"><link name="${name}_${n}"><xacro:insert_block name="block"/></link></xacro:macro>
  <xacro:m name="a" n="${y.a * inc.w}"><visual/></xacro:m>
  <link name="b_${'%d' % 1 if False else int(y['angle'] * 2 / pi)}"/>
  <link name="c_${y.nested.k}_${len(y.list)}_$(arg scale)_$(eval scale * 2)"/>
  <xacro:if value="${y.a == 2 and not False}"><link name="d"/></xacro:if>
  <xacro:unless value="${radians(180) > 3}"><link name="never"/></xacro:unless>
</robot>""")
    assert _link_names(xc.expand(top).urdf) == ["a_6", "b_1", "c_v_2_2_4", "d"]


def test_loaded_yaml_literals_and_arguments_stay_text(tmp_path):
    _write(tmp_path / "p" / "data.yaml", "name: '${1+1}'\n")
    top = _write(tmp_path / "p" / "top.xacro", HEAD + """
  <xacro:arg name="n" default="x"/>
  <link name="yaml_${xacro.load_yaml('data.yaml')['name']}"/>
  <link name="literal_$${1+1}"/>
  <link name="arg_$(arg n)"/>
</robot>""")
    assert _link_names(xc.expand(top, {"n": "${2+2}"}).urdf) == ["yaml_${1+1}", "literal_${1+1}", "arg_${2+2}"]


def test_relative_names_are_relative_to_the_including_file_not_the_current_folder(tmp_path, monkeypatch):
    _write(tmp_path / "pkg" / "urdf" / "part.xacro", HEAD + '<link name="from_the_package"/></robot>')
    _write(tmp_path / "pkg" / "urdf" / "data.yaml", "v: package\n")
    top = _write(tmp_path / "pkg" / "urdf" / "top.xacro", HEAD + '<xacro:include filename="part.xacro"/>'
                 '<link name="${xacro.load_yaml(\'data.yaml\').v}"/></robot>')
    cwd = tmp_path / "cwd"
    _write(cwd / "part.xacro", HEAD + '<link name="from_the_current_folder"/></robot>')
    _write(cwd / "data.yaml", "v: current_folder\n")
    monkeypatch.chdir(cwd)
    assert _link_names(xc.expand(top).urdf) == ["from_the_package", "package"]


def test_the_home_package_is_found_by_package_xml_and_packages_beside_it_only(tmp_path):
    ws = tmp_path / "ws" / "src"
    _write(ws / "robot_support" / "package.xml", "<package><name>robot_support</name></package>")
    _write(ws / "resources" / "package.xml", "<package><name>shared_resources</name></package>")
    _write(tmp_path / "ws" / "elsewhere" / "package.xml", "<package><name>elsewhere</name></package>")
    deep = ws / "robot_support" / "urdf" / "inc"
    deep.mkdir(parents=True)
    assert xc.home_package(deep) == ws / "robot_support"
    assert xc.find_package("shared_resources", deep) == ws / "resources"          # a sibling
    assert xc.find_package("elsewhere", deep) is None                             # beside an ancestor: never
    assert xc.find_package("elsewhere", deep, [tmp_path / "ws"]) == tmp_path / "ws" / "elsewhere"
    no_manifest = tmp_path / "plain" / "arm" / "robots"
    no_manifest.mkdir(parents=True)
    assert xc.home_package(no_manifest) == tmp_path / "plain" / "arm"            # above a urdf/robots/… folder


@pytest.mark.parametrize("include, reason", [
    ("{outside}/secret.xacro", "outside the description's packages"),
    ("../../outside/secret.xacro", "outside the description's packages"),
    ("link_out.xacro", "outside the description's packages"),
    ("$(find outside)/secret.xacro", "$(find outside): no folder named 'outside'"),
    ("$(find ../outside)/secret.xacro", "not a ROS package name"),
    ("/*/*.xacro", "outside the description's packages"),
])
def test_reads_outside_the_packages_are_refused(tmp_path, include, reason):
    outside = tmp_path / "outside"
    _write(outside / "secret.xacro", HEAD + '<link name="SECRET"/></robot>')
    pkg = tmp_path / "ws" / "pkg"
    _write(pkg / "package.xml", "<package><name>pkg</name></package>")
    (pkg / "urdf").mkdir()
    (pkg / "urdf" / "link_out.xacro").symlink_to(outside / "secret.xacro")
    top = _write(pkg / "urdf" / "top.xacro", HEAD + f'<xacro:include filename="{include.format(outside=outside)}"/>'
                 "</robot>")
    with pytest.raises(xc.XacroError) as exc:
        xc.expand(top)
    assert reason in str(exc.value) and "SECRET" not in str(exc.value) and "\n" not in str(exc.value)
    with pytest.raises(xc.XacroError, match="outside the description's packages"):
        xc.expand(_write(pkg / "urdf" / "yaml.xacro", HEAD + f"<link name=\"${{xacro.load_yaml('{outside}/x.yaml')}}\"/>"
                         "</robot>"))


def test_the_environment_is_read_only_for_named_variables(tmp_path, monkeypatch):
    monkeypatch.setenv("ROBOT_PREFIX", "left_")
    top = _write(tmp_path / "p" / "env.xacro", HEAD + '<link name="$(env ROBOT_PREFIX)a"/>'
                 '<link name="$(optenv ROBOT_UNSET fallback)"/></robot>')
    with pytest.raises(xc.XacroError, match=r"\$\(env ROBOT_PREFIX\).*--allow-env"):
        xc.expand(top)
    assert _link_names(xc.expand(top, allow_env=["ROBOT_PREFIX", "ROBOT_UNSET"]).urdf) == ["left_a", "fallback"]
    with pytest.raises(xc.XacroError, match="--allow-env takes an environment variable name"):
        xc.expand(top, allow_env=["A=B"])
    with pytest.raises(xc.XacroError, match=r"\$\(cwd\) is not read"):
        xc.expand(_write(tmp_path / "p" / "cwd.xacro", HEAD + '<link name="$(cwd)"/></robot>'))


def test_a_refused_expression_names_the_file_line_and_element(tmp_path):
    _write(tmp_path / "p" / "macros.xacro", HEAD + '<xacro:macro name="m">\n  <link name="${().__class__}"/>\n'
           "</xacro:macro></robot>")
    top = _write(tmp_path / "p" / "top.xacro", HEAD + '<xacro:include filename="macros.xacro"/>\n<xacro:m/>\n</robot>')
    with pytest.raises(xc.XacroError) as exc:
        xc.expand(top)
    assert str(exc.value).startswith(f"{tmp_path / 'p' / 'macros.xacro'}:4: <link name='${{().__class__}}'>: "
                                     "expression '().__class__': a tuple literal is not allowed")


def test_the_macro_parameter_matcher_is_xacros_pattern_in_linear_time():
    import time
    import xacro
    from hypothesis import given, strategies as st
    from crosscheck.verify import xacro_run

    @given(st.text(alphabet="a '\"$:{}()=^|\n\tx", max_size=12))
    def same(s):
        m = xacro.re_macro_arg.match(s)
        assert xacro_run.match_macro_arg(s) == (m.groups() if m else None)
        if s.strip():                                    # (both fail alike on a blank one)
            assert xacro_run.parse_macro_arg(s) == xacro.parse_macro_arg(s)

    same()
    start = time.perf_counter()
    assert xacro_run.match_macro_arg("a:=" + "'x'" * 10_000 + '"') is None            # xacro's: hours at 30
    assert time.perf_counter() - start < 1.0


def test_the_name_check_is_xacros_without_a_parser():
    import xacro
    from hypothesis import given, strategies as st
    from crosscheck.verify import xacro_run

    @given(st.one_of(st.text(max_size=8), st.sampled_from(["True", "None", "match", "ﬁ", "x ", " x", "__debug__", "é1"])))
    def same(name):
        assert xacro_run.is_valid_name(name) == xacro.is_valid_name(name)

    same()


# -- the message of an expansion that failed --------------------------------------------------------

class _Wrapped(Exception):
    """As xacro wraps an error of an inner evaluation: the inner one in `.exc`."""

    def __init__(self, inner: BaseException | None):
        super().__init__("wrapped")
        self.exc = inner


def test_the_cause_is_the_innermost_error_of_ours_through_every_kind_of_wrapping():
    ours = xc.XacroError("the include is outside the description's packages")
    assert xc._cause(_Wrapped(_Wrapped(ours))) is ours                        # xacro's .exc, twice
    try:
        try:
            raise ours
        except xc.XacroError as exc:
            raise RuntimeError("while expanding") from exc
    except RuntimeError as exc:
        assert xc._cause(exc) is ours                                        # __cause__
    try:
        try:
            raise ours
        except xc.XacroError:
            raise KeyError("in handling")
    except KeyError as exc:
        assert xc._cause(exc) is ours                                        # __context__
    inner = KeyError("met twice")
    twice = _Wrapped(inner)
    twice.__cause__, twice.__context__ = inner, ours                         # met again, then ours
    assert xc._cause(twice) is ours
    first, second = ValueError("a"), ValueError("b")
    first.__context__, second.__context__ = second, first                   # a cycle, none of ours
    assert xc._cause(first) is first
    plain = _Wrapped(None)
    assert xc._cause(plain) is plain


class _At:
    """What `_message` reads of a run: its label and where xacro was (file, line, element), if known."""

    def __init__(self, label: str, where):
        self.label, self.where = label, where


@pytest.mark.parametrize("where, exc, message", [
    (("robot.xacro", 12, "xacro:include"), xc.XacroError("no such   file\n here"),
     "robot.xacro:12: xacro:include: no such file here"),
    (("robot.xacro", None, "link"), xc.XacroError("bad"), "robot.xacro: link: bad"),
    ((None, None, "joint"), xc.XacroError("bad"), "top.xacro: joint: bad"),
    (None, xc.XacroError("bad"), "top.xacro: bad"),
    (None, _Wrapped(KeyError()), "top.xacro: wrapped"),
    (None, ValueError(""), "top.xacro: ValueError"),
    (None, RecursionError("maximum recursion depth exceeded"),
     "top.xacro: nested too deeply to expand (macros, includes or elements)"),
    (("robot.xacro", 3, "link"), _Wrapped(xc.safexml.XmlError("inc.xacro", 7, "not well-formed")),
     "inc.xacro:7: not well-formed"),                                    # an XML error names its own place
])
def test_a_failed_expansion_names_where_it_was_and_its_innermost_cause(where, exc, message):
    assert xc._message(_At("top.xacro", where), exc) == message


def test_a_long_cause_is_cut_to_300_characters():
    text = xc._message(_At("top.xacro", None), xc.XacroError("x" * 1000))
    assert text == "top.xacro: " + xc.expr.shorten("x" * 1000, 300) and len(text) < 400
