package rt.bench;

import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Collectors;
import rt.bench.AccuracyBenchmark.Row;

/** Checks the targets on the benchmark's rows and says, per scene, by how much each is met or missed. */
final class Targets {
    private Targets() {}

    /** The adaptive setting recommended as the default: --adaptive --spp 64 --threshold 2. */
    static final String DEFAULT_ADAPTIVE = "adaptive 64 T2";

    static String summary(List<Row> rows) {
        Map<String, List<Row>> byScene = rows.stream().collect(Collectors.groupingBy(Row::scene, TreeMap::new, Collectors.toList()));
        StringBuilder s = new StringBuilder("targets, per scene:\n");
        s.append(String.format(Locale.ROOT, "%-24s %22s %22s %14s %s%n", "scene", "default adaptive time", "best adaptive time",
                "u16/u1 time", "adaptive vs uniform at equal time"));
        int met1 = 0, metBest = 0, met2 = 0, met3 = 0;
        for (Map.Entry<String, List<Row>> e : byScene.entrySet()) {
            List<Row> r = e.getValue();
            Row u1 = find(r, "uniform 1"), u16 = find(r, "uniform 16");
            Row def = find(r, DEFAULT_ADAPTIVE);
            double defRatio = def.renderMs() / u16.renderMs();
            boolean defOk = def.error().rmse() <= u16.error().rmse() && defRatio <= 0.5;
            // the cheapest adaptive setting at least as accurate as uniform 16
            Row best = null;
            for (Row a : r) {
                if (a.setting().adaptive() && a.error().rmse() <= u16.error().rmse() && (best == null || a.renderMs() < best.renderMs())) best = a;
            }
            boolean bestOk = best != null && best.renderMs() <= 0.5 * u16.renderMs();
            double costRatio = u16.renderMs() / u1.renderMs();
            int worse = 0, compared = 0;
            StringBuilder notes = new StringBuilder();
            for (Row a : r) {
                if (!a.setting().adaptive()) continue;
                double u = uniformAt(r, a.renderMs());
                if (Double.isNaN(u)) continue;
                compared++;
                if (a.error().rmse() > u) {
                    worse++;
                    notes.append(String.format(Locale.ROOT, " %s %.3f>%.3f", a.setting().name(), a.error().rmse(), u));
                }
            }
            met1 += defOk ? 1 : 0;
            metBest += bestOk ? 1 : 0;
            met2 += worse == 0 ? 1 : 0;
            met3 += costRatio <= 17 ? 1 : 0;
            s.append(String.format(Locale.ROOT, "%-24s %8.2fx u16 RMSE %s %9s %5.2fx %-6s %6.1fx %-4s %d/%d better%s%n", e.getKey(),
                    defRatio, def.error().rmse() <= u16.error().rmse() ? "ok " : "hi ", defOk ? "MET" : "MISSED",
                    best == null ? Double.NaN : best.renderMs() / u16.renderMs(), best == null ? "none" : bestOk ? "MET" : "MISSED",
                    costRatio, costRatio <= 17 ? "MET" : "MISSED", compared - worse, compared, notes));
        }
        int n = byScene.size();
        s.append(String.format(Locale.ROOT, "adaptive (%s) at u16's RMSE in <= half its time: %d/%d scenes; some adaptive setting: %d/%d;%n"
                + "adaptive never worse than uniform at equal time: %d/%d; uniform 16 <= 17x uniform 1: %d/%d",
                DEFAULT_ADAPTIVE, met1, n, metBest, n, met2, n, met3, n));
        return s.toString();
    }

    static Row find(List<Row> rows, String setting) {
        return rows.stream().filter(r -> r.setting().name().equals(setting)).findFirst().orElseThrow();
    }

    /**
     * Uniform sampling's RMSE at render time t, interpolated log–log between the uniform
     * settings around t; NaN outside their range (or where uniform's RMSE is 0).
     */
    static double uniformAt(List<Row> rows, double t) {
        List<Row> u = rows.stream().filter(r -> !r.setting().adaptive()).sorted((a, b) -> Double.compare(a.renderMs(), b.renderMs())).toList();
        for (int i = 0; i + 1 < u.size(); i++) {
            Row a = u.get(i), b = u.get(i + 1);
            if (t >= a.renderMs() && t <= b.renderMs()) {
                if (a.error().rmse() <= 0 || b.error().rmse() <= 0) return Math.max(a.error().rmse(), b.error().rmse());
                double f = Math.log(t / a.renderMs()) / Math.log(b.renderMs() / a.renderMs());
                return Math.exp(Math.log(a.error().rmse()) + f * Math.log(b.error().rmse() / a.error().rmse()));
            }
        }
        return Double.NaN;
    }
}
