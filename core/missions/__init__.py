"""Mission export: the shared mission model, its writers and readers (KML, DJI WPML, QGC .plan, WPL 110)."""

from .kml import kml_document, read_kml, write_kml
from .model import ACTIONS, HEIGHT_REFS, Mission, MissionItem, mission_from_flight
from .qgc import (
    mission_items,
    plan_dict,
    read_plan,
    read_plan_mission,
    read_wpl,
    read_wpl_mission,
    validate_plan,
    wpl_text,
    write_plan,
    write_wpl,
)

__all__ = [
    "ACTIONS",
    "HEIGHT_REFS",
    "Mission",
    "MissionItem",
    "mission_from_flight",
    "kml_document",
    "read_kml",
    "write_kml",
    "mission_items",
    "plan_dict",
    "read_plan",
    "read_wpl",
    "read_plan_mission",
    "read_wpl_mission",
    "wpl_text",
    "validate_plan",
    "write_plan",
    "write_wpl",
]
