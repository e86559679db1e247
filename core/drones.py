"""Drone presets: endurance, speeds and mission limits used to cut flights per battery."""

from __future__ import annotations

from dataclasses import dataclass

from .errors import InputError

__all__ = ["Drone", "DRONES", "drone_preset", "drone_key"]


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
    """A preset by name, case-insensitive (``P4RTK``, ``M300``, ``M350``, ``M3E``, ``QUAD``)."""
    return DRONES[drone_key(name)]
