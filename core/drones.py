"""Drone presets: endurance, speeds and mission limits used to cut flights per battery."""

from __future__ import annotations

from dataclasses import dataclass

from .errors import InputError

__all__ = ["Drone", "DRONES", "DEFAULT_CAMERA", "drone_preset", "drone_key", "default_camera"]


@dataclass(frozen=True)
class Drone:
    """A multirotor as the planner needs it.

    Attributes
    ----------
    endurance_min : float
        planning endurance of one battery (minutes), below the maker's hover figure
    reserve_min : float
        time kept in the battery at landing (minutes)
    cruise_speed, max_speed, min_speed : float
        horizontal speeds (m/s)
    climb_speed, descent_speed : float
        vertical speeds (m/s)
    max_waypoints : int
        waypoints one mission may hold (DJI apps lag above about 100–200; PX4 holds 500 items)
    """

    name: str
    endurance_min: float
    reserve_min: float
    cruise_speed: float
    max_speed: float
    min_speed: float
    climb_speed: float
    descent_speed: float
    max_waypoints: int

    def __post_init__(self) -> None:
        if not self.endurance_min > self.reserve_min >= 0:
            raise InputError(
                f"drone {self.name!r}: endurance {self.endurance_min} min ({{endurance_min}}) must exceed the reserve "
                f"{self.reserve_min} min ({{reserve_min}})", param="endurance_min"
            )
        for name in ("cruise_speed", "max_speed", "climb_speed", "descent_speed"):
            if not getattr(self, name) > 0:
                raise InputError(f"drone {self.name!r}: {name} must be > 0 m/s, got {getattr(self, name)}")

    @property
    def usable_s(self) -> float:
        """Seconds of flight per battery after the reserve."""
        return (self.endurance_min - self.reserve_min) * 60.0

    def with_(self, **changes) -> Drone:
        from dataclasses import replace

        return replace(self, **changes)


#: presets (endurance: the maker's figure less about 20 % for wind and ageing batteries)
DRONES: dict[str, Drone] = {
    # Phantom 4 RTK: 30 min hover by the maker; 25 min planned, as the issue suggests
    "P4RTK": Drone("DJI Phantom 4 RTK", 25.0, 4.0, 5.0, 14.0, 1.0, 5.0, 3.0, 99),
    # Matrice 300 RTK with P1: about 38 min with a payload
    "M300": Drone("DJI Matrice 300 RTK", 38.0, 6.0, 5.0, 17.0, 1.0, 6.0, 5.0, 199),
    "M350": Drone("DJI Matrice 350 RTK", 40.0, 6.0, 5.0, 17.0, 1.0, 6.0, 5.0, 199),
    # Mavic 3 Enterprise: 45 min hover by the maker
    "M3E": Drone("DJI Mavic 3 Enterprise", 36.0, 5.0, 5.0, 15.0, 1.0, 6.0, 6.0, 199),
    # --- DJI WPML drones added for issue 23.  Maker figures: DJI's specification pages
    # (enterprise.dji.com/<product>/specs: "Max Flight Time", "Max Hover Time", "Max Horizontal
    # Speed", "Max Ascent/Descent Speed"); planned endurance = the hover time less about 20 %,
    # as for the M3E above; climb/descent kept at 6 m/s (below the makers' figures, as for the
    # M3E); top speed capped at WPML's 15 m/s by the writer.  Waypoint limit: DJI documents no
    # Pilot 2 / FlightHub 2 cap (formats.md: unconfirmed); 199 like the other DJI presets,
    # since the apps lag on longer routes.
    # Matrice 4E / 4T: 49 min flight, 42 min hover, 21 m/s, ascent 10 / descent 8 m/s
    "M4E": Drone("DJI Matrice 4E", 34.0, 5.0, 5.0, 21.0, 1.0, 6.0, 6.0, 199),
    "M4T": Drone("DJI Matrice 4T", 34.0, 5.0, 5.0, 21.0, 1.0, 6.0, 6.0, 199),
    # Matrice 400 with a Zenmuse P1: 59 min flight, 53 min hover without payload; the P1
    # (0.8 kg) costs about 10 min (DJI's payload-endurance chart: unconfirmed): 42 min hover,
    # 34 min planned; 25 m/s, ascent 10 / descent 8 m/s
    "M400": Drone("DJI Matrice 400", 34.0, 6.0, 5.0, 25.0, 1.0, 6.0, 6.0, 199),
    # Dock 2 drones Matrice 3D / 3TD: 50 min flight, 40 min hover, 21 m/s, ascent/descent 6 m/s
    "M3D": Drone("DJI Matrice 3D (Dock 2)", 32.0, 5.0, 5.0, 21.0, 1.0, 6.0, 6.0, 199),
    "M3TD": Drone("DJI Matrice 3TD (Dock 2)", 32.0, 5.0, 5.0, 21.0, 1.0, 6.0, 6.0, 199),
    # Dock 3 drones Matrice 4D / 4TD: 54 min flight, 47 min hover, 21 m/s, ascent 10 / descent 8 m/s
    "M4D": Drone("DJI Matrice 4D (Dock 3)", 37.0, 5.0, 5.0, 21.0, 1.0, 6.0, 6.0, 199),
    "M4TD": Drone("DJI Matrice 4TD (Dock 3)", 37.0, 5.0, 5.0, 21.0, 1.0, 6.0, 6.0, 199),
    # a generic PX4 / ArduPilot quadcopter
    "QUAD": Drone("PX4/ArduPilot quadcopter", 20.0, 4.0, 5.0, 12.0, 1.0, 3.0, 2.0, 500),
}


def drone_key(name: str) -> str:
    """The preset key of ``name``, case-insensitive (``p4rtk`` → ``P4RTK``)."""
    key = str(name).strip().upper().replace(" ", "").replace("-", "")
    if key not in DRONES:
        raise InputError(f"unknown {{drone}} {name!r}; presets are {', '.join(DRONES)}", param="drone")
    return key


def drone_preset(name: str) -> Drone:
    """A preset by name, case-insensitive (``P4RTK``, ``M300``, ``M350``, ``M3E``, ``M4E``, ...)."""
    return DRONES[drone_key(name)]


#: the camera a drone flies with when none is given: its integrated camera, else the P1
DEFAULT_CAMERA = {"M3E": "M3E", "M4E": "M4E", "M4T": "M4T", "M3D": "M3D", "M3TD": "M3TD", "M4D": "M4D",
                  "M4TD": "M4TD", "P4RTK": "FC6310R"}


def default_camera(drone: str) -> str:
    """The camera preset of ``drone`` when no camera is given (``P1`` for the M300/M350/M400)."""
    try:
        return DEFAULT_CAMERA.get(drone_key(drone), "P1")
    except InputError:
        return "P1"
