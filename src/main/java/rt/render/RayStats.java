package rt.render;

/** Rays cast during a render, by kind. */
public record RayStats(long primary, long shadow, long reflection) {
    public long total() { return primary + shadow + reflection; }

    RayStats plus(RayStats o) {
        return new RayStats(primary + o.primary, shadow + o.shadow, reflection + o.reflection);
    }
}
