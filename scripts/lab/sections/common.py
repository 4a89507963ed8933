"""Shared by the sections: how a figure that is missing or not measurable reads."""

# onlab bench leaves a shading figure null where the row's frames were not slower than the unlit
# floor's beyond the floor's noise, and an error figure null where it was not measured.
NOT_MEASURABLE = "not measurable at this size"
# The target for the unlit floor: at most this share of an on-full frame.
FLOOR_SHARE_GOAL = 0.3


def cell(value, fmt, empty=NOT_MEASURABLE):
    return empty if value is None else fmt % value


def shading_text(ms):
    """'2.19 ms', or the reason there is no figure."""
    return cell(ms, "%.2f ms")




def met_rows(rows):
    """A targets table: (name, measured, "<=" or ">=", limit) a row; a measured None reads as not
    measurable."""
    out = ["| target | measured | met |", "|---|---|---|"]
    for name, value, op, limit in rows:
        if value is None:
            out.append("| %s | %s | - |" % (name, NOT_MEASURABLE))
            continue
        ok = value <= limit if op == "<=" else value >= limit
        out.append("| %s | %.3g | %s |" % (name, value, "yes" if ok else "**no**"))
    return out
