package rt.render;

/**
 * Rays cast during a render, by kind, and the queries among them that gave up after
 * {@link rt.accel.Intersector#LEVEL_BUDGET} nested instances (copies a ray cannot tell apart).
 */
public record RayStats(long primary, long shadow, long reflection, long abandoned) {
    public RayStats(long primary, long shadow, long reflection) { this(primary, shadow, reflection, 0); }

    public long total() { return primary + shadow + reflection; }

    RayStats plus(RayStats o) {
        return new RayStats(primary + o.primary, shadow + o.shadow, reflection + o.reflection, abandoned + o.abandoned);
    }
}
