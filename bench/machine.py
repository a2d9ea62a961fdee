"""bench/machine.py: what every Python bench's JSON records of the host it ran on, under "machine".

The CPU model as /proc/cpuinfo names it, with the family and model numbers (cloud hosts often name
only "AMD EPYC": "25 1" is Zen 3, "25 17" Zen 4), the instruction-set level the imported cgaprt
extension runs at, the core count, the platform and the load average when it was called.
"""

from __future__ import annotations

import os
import platform


def _cpuinfo(field: str) -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for line in fh:
                key, sep, value = line.partition(":")
                if sep and key.strip() == field:
                    return value.strip()
    except OSError:
        pass
    return ""


def host() -> dict:
    """The CPU, cores, platform and load average (no cgaprt import)."""
    return {
        "cpu": _cpuinfo("model name") or platform.processor() or "unknown",
        "cpu_family_model": f"{_cpuinfo('cpu family')} {_cpuinfo('model')}".strip(),
        "cpu_count": os.cpu_count(),
        "platform": platform.platform(),
        "load_average": os.getloadavg(),
    }


def machine() -> dict:
    """host() and the level this process's cgaprt extension runs at (CGAPRT_ISA may force it)."""
    import cgaprt

    return {**host(), "isa": cgaprt.ISA_LEVEL}
