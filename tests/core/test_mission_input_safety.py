"""Untrusted mission inputs: every refusal is one InputError line naming the file, nothing resolved or extracted."""

from __future__ import annotations

import io
import struct
import zipfile

import pytest
from ovp_planner.core.errors import InputError
from ovp_planner.core.missions import safe
from ovp_planner.core.missions.read import read_missions

from .test_mission_read import _wpml_waylines

WL = "wpmz/waylines.wpml"
GOOD_WL = _wpml_waylines([(113.9, 22.5, 30.0), (113.9005, 22.5, 30.0)], {})


def _kmz(entries) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        for n, b in entries.items():
            zf.writestr(n, b)
    return buf.getvalue()


def _refused(path, match: str | None = None) -> str:
    with pytest.raises(InputError) as exc:
        read_missions(path)
    msg = str(exc.value)
    assert "\n" not in msg and str(path) in msg
    msg = msg.replace(str(path), "<file>")  # the test's tmp path may contain any word
    if match:
        assert match in msg
    return msg


def test_good_waylines_read(tmp_path):
    p = tmp_path / "ok.kmz"
    p.write_bytes(_kmz({WL: GOOD_WL}))
    assert len(read_missions(p)[0].items) == 4


def test_unknown_format(tmp_path):
    p = tmp_path / "mission.plan"
    p.write_bytes(b"\x00\x01binary junk")
    _refused(p, "known format")
    q = tmp_path / "m.kml"
    q.write_text("<gpx><trk/></gpx>")
    _refused(q, "known format")


def test_kmz_without_waylines(tmp_path):
    p = tmp_path / "none.kmz"
    p.write_bytes(_kmz({"wpmz/template.kml": b"<kml/>"}))
    _refused(p, "waylines")
    q = tmp_path / "empty.kmz"
    q.write_bytes(_kmz({WL: _wpml_waylines([], {})}))
    _refused(q, "no waypoint")


@pytest.mark.parametrize("entry", [WL, "wpmz/template.kml"])
def test_malformed_xml_in_kmz(tmp_path, entry):
    entries = {WL: GOOD_WL, entry: b"<kml><Document><Folder>"}
    p = tmp_path / "bad.kmz"
    p.write_bytes(_kmz(entries))
    _refused(p, "not well-formed")


def test_malformed_kml(tmp_path):
    p = tmp_path / "bad.kml"
    p.write_text("<kml xmlns='http://www.opengis.net/kml/2.2'><Document>")
    _refused(p, "not well-formed")


LAUGHS = b"""<?xml version="1.0"?>
<!DOCTYPE kml [<!ENTITY a "lol"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;"><!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">
<!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;"><!ENTITY e "&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;"><!ENTITY f "&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;">
<!ENTITY g "&f;&f;&f;&f;&f;&f;&f;&f;&f;&f;"><!ENTITY h "&g;&g;&g;&g;&g;&g;&g;&g;&g;&g;"><!ENTITY i "&h;&h;&h;&h;&h;&h;&h;&h;&h;&h;">]>
<kml xmlns="http://www.opengis.net/kml/2.2"><Document><name>&i;</name></Document></kml>"""


def _xxe(secret) -> bytes:
    return (f'<?xml version="1.0"?><!DOCTYPE kml [<!ENTITY s SYSTEM "file://{secret}">]>'
            '<kml xmlns="http://www.opengis.net/kml/2.2"><Document><Placemark><name>&s;</name>'
            '<Point><coordinates>8,47,10</coordinates></Point></Placemark></Document></kml>').encode()


def test_billion_laughs_refused_before_parsing(tmp_path, monkeypatch):
    calls = []
    monkeypatch.setattr(safe.ET, "fromstring", lambda *a, **k: calls.append(a) or pytest.fail("parsed"))
    p = tmp_path / "laughs.kml"
    p.write_bytes(LAUGHS)
    _refused(p, "DTD")
    k = tmp_path / "laughs.kmz"
    k.write_bytes(_kmz({WL: LAUGHS}))
    _refused(k, "DTD")
    u16 = tmp_path / "laughs16.kml"
    u16.write_bytes(LAUGHS.decode().replace('<?xml version="1.0"?>', '<?xml version="1.0" encoding="UTF-16"?>').encode("utf-16"))
    _refused(u16, "DTD")
    assert calls == []


def test_external_entity_never_resolved(tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text("TOP-SECRET-CONTENT")
    for name, data in (("xxe.kml", _xxe(secret)), ("xxe.kmz", _kmz({WL: _xxe(secret)}))):
        p = tmp_path / name
        p.write_bytes(data)
        msg = _refused(p, "entity")
        assert "TOP-SECRET" not in msg


@pytest.mark.parametrize("name", ["../evil.wpml", "/etc/evil.wpml", "wpmz/../../evil", "C:/evil.wpml", "..\\evil"])
def test_zip_slip_refused_and_nothing_extracted(tmp_path, name, monkeypatch):
    monkeypatch.chdir(tmp_path)
    p = tmp_path / "slip.kmz"
    p.write_bytes(_kmz({WL: GOOD_WL, name: b"x"}))
    before = sorted(tmp_path.parent.rglob("*evil*"))
    _refused(p, "zip-slip")
    assert sorted(tmp_path.parent.rglob("*evil*")) == before


def test_declared_size_over_the_limit(tmp_path, monkeypatch):
    monkeypatch.setattr(safe, "MAX_KMZ_BYTES", 1 << 20)
    p = tmp_path / "big.kmz"
    p.write_bytes(_kmz({WL: GOOD_WL, "wpmz/res/pad.bin": b"\0" * (2 << 20)}))
    _refused(p, "limit")


def _lie(data: bytes, size: int) -> bytes:
    """The KMZ with every entry's declared uncompressed size replaced by ``size`` (local and central headers)."""
    b = bytearray(data)
    for sig, off in ((b"PK\x03\x04", 22), (b"PK\x01\x02", 24)):
        i = b.find(sig)
        while i != -1:
            b[i + off:i + off + 4] = struct.pack("<I", size)
            i = b.find(sig, i + 4)
    return bytes(b)


def test_lying_header_stops_at_the_limit(tmp_path, monkeypatch):
    monkeypatch.setattr(safe, "MAX_KMZ_BYTES", 1 << 20)
    p = tmp_path / "liar.kmz"
    p.write_bytes(_lie(_kmz({"wpmz/res/pad.bin": b"\0" * (8 << 20)}), 100))
    with zipfile.ZipFile(p) as zf:
        assert sum(i.file_size for i in zf.infolist()) == 100  # the header claims 100 bytes
    msg = _refused(p)
    assert "limit" in msg or "CRC" in msg or "Bad" in msg  # stopped by the limit or by zipfile's own check


def test_limit_counted_while_reading(tmp_path, monkeypatch):
    """The running count refuses even when the declared sizes pass (the limit is checked twice)."""
    p = tmp_path / "two.kmz"
    p.write_bytes(_kmz({"a": b"\0" * 600_000, "b": b"\0" * 600_000}))
    real = zipfile.ZipFile.infolist

    def small(self):  # what a lying central directory would declare
        out = []
        for i in real(self):
            j = zipfile.ZipInfo(i.filename)
            j.file_size = 1
            out.append(j)
        return out

    monkeypatch.setattr(zipfile.ZipFile, "infolist", small)
    with pytest.raises(InputError) as exc:
        safe.open_kmz(p, limit=1_000_000)
    msg = str(exc.value).replace(str(p), "<file>")
    assert "\n" not in msg and "hold more than the 0.954 MB limit" in msg
