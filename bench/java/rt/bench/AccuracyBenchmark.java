package rt.bench;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import rt.output.PngWriter;
import rt.parse.SceneReader;
import rt.render.Image;
import rt.render.Mode;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.scene.Scene;

/**
 * Run time against error: renders each scene of the suite uniformly at 1, 4, 16 and 64 spp and
 * adaptively at several thresholds, and compares each with a 1024-spp ground truth (cached).
 * Prints a table, writes CSV and plots. Run through {@code bench/accuracy.sh}.
 *
 * <p>Arguments (all optional): {@code --size WxH} (default 128x128), {@code --repeats N}
 * in-process renders per setting, best kept (default 3), {@code --out DIR} (bench-out),
 * {@code --docs DIR} (docs: gets accuracy.csv and images/accuracy-*.png), {@code --jar FILE}
 * (target/rt.jar) for the whole-process timings, {@code --reference DIR} (../shared/reference),
 * {@code --scenes A,B} (all).
 */
public final class AccuracyBenchmark {
    static final int TRUTH_SPP = 1024;

    /** One sampling setting: uniform N spp, or adaptive with at most N spp and threshold T. */
    record Setting(String name, int spp, boolean adaptive, double threshold) {
        RenderOptions apply(RenderOptions o) {
            RenderOptions s = o.withSamples(spp);
            return adaptive ? s.withAdaptive(threshold) : s.withUniform();
        }

        List<String> cliArgs() {
            List<String> a = new ArrayList<>(List.of("--spp", Integer.toString(spp)));
            if (adaptive) a.addAll(List.of("--adaptive", "--threshold", fmt(threshold)));
            return a;
        }
    }

    static final List<Setting> SETTINGS = List.of(
            new Setting("uniform 1", 1, false, 0), new Setting("uniform 4", 4, false, 0),
            new Setting("uniform 16", 16, false, 0), new Setting("uniform 64", 64, false, 0),
            new Setting("adaptive 16 T2", 16, true, 2), new Setting("adaptive 64 T16", 64, true, 16),
            new Setting("adaptive 64 T8", 64, true, 8),
            new Setting("adaptive 64 T4", 64, true, 4), new Setting("adaptive 64 T2", 64, true, 2),
            new Setting("adaptive 64 T1", 64, true, 1));

    /** One measured render. */
    record Row(String scene, Setting setting, double wallMs, double renderMs, double processMs, double samplesPerPixel, double megaRays, ImageError error) {}

    public static void main(String[] args) throws Exception {
        Map<String, String> opt = new LinkedHashMap<>(Map.of("--size", "128x128", "--repeats", "3", "--out", "bench-out",
                "--docs", "docs", "--jar", "target/rt.jar", "--reference", "../shared/reference", "--scenes", "all"));
        for (int i = 0; i + 1 < args.length; i += 2) {
            if (!opt.containsKey(args[i])) throw new IllegalArgumentException("unknown option " + args[i]);
            opt.put(args[i], args[i + 1]);
        }
        String[] wh = opt.get("--size").split("x");
        int w = Integer.parseInt(wh[0]), h = Integer.parseInt(wh[1]), repeats = Integer.parseInt(opt.get("--repeats"));
        Path out = Path.of(opt.get("--out")), docs = Path.of(opt.get("--docs")), jar = Path.of(opt.get("--jar"));
        Files.createDirectories(out.resolve("scenes"));
        Files.createDirectories(out.resolve("truth"));

        Map<String, Path> suite = suite(Path.of(opt.get("--reference")), out.resolve("scenes"));
        if (!opt.get("--scenes").equals("all")) suite.keySet().retainAll(List.of(opt.get("--scenes").split(",")));
        int threads = Runtime.getRuntime().availableProcessors();
        java.lang.management.ThreadMXBean cpu = java.lang.management.ManagementFactory.getThreadMXBean();
        System.out.printf(Locale.ROOT, "accuracy benchmark: %d scenes at %dx%d, %d threads, truth %d spp, %n"
                + "cpu: CPU ms of a 1-thread render, best of >= %d runs (more, up to 20, until 1.5 s in all); render: in-process"
                + " wall ms with all threads, best of >= 2 runs (up to 20, until 0.3 s); process: wall ms of java -jar rt.jar, one run%n",
                suite.size(), w, h, threads, TRUTH_SPP, repeats);
        System.out.printf("%-20s %-15s %8s %8s %8s %7s %7s %8s %4s %7s%n", "scene", "setting", "wall", "cpu", "process",
                "spp", "Mrays", "RMSE", "max", "%>1");
        long start = System.nanoTime();
        List<Row> rows = new ArrayList<>();
        for (Map.Entry<String, Path> e : suite.entrySet()) {
            String name = e.getKey();
            String text = Files.readString(e.getValue(), StandardCharsets.UTF_8);
            Scene scene = SceneReader.read(text).scene();
            RenderOptions base = new RenderOptions(w, h, 1, Mode.REFERENCE, threads);
            Image truth = truth(scene, text, base, out.resolve("truth"), name);
            for (Setting s : SETTINGS) {
                // CPU time of a 1-thread render (the calling thread renders it), immune to other users of the machine
                Renderer single = new Renderer(scene, s.apply(base).withThreads(1));
                double bestCpu = Double.POSITIVE_INFINITY, total = 0;
                Image img = null;
                for (int k = 0; k < 20 && (k < repeats || total < 1500); k++) {
                    long c0 = cpu.getCurrentThreadCpuTime(), t0 = System.nanoTime();
                    img = single.render(scene.camera());
                    bestCpu = Math.min(bestCpu, (cpu.getCurrentThreadCpuTime() - c0) / 1e6);
                    total += (System.nanoTime() - t0) / 1e6;
                }
                // wall time with all threads, best of a few
                Renderer r = new Renderer(scene, s.apply(base));
                double best = Double.POSITIVE_INFINITY;
                total = 0;
                for (int k = 0; k < 20 && (k < 2 || total < 300); k++) {
                    long t0 = System.nanoTime();
                    Image again = r.render(scene.camera());
                    double ms = (System.nanoTime() - t0) / 1e6;
                    best = Math.min(best, ms);
                    total += ms;
                    if (!java.util.Arrays.equals(again.rgb(), img.rgb())) {
                        throw new IllegalStateException(name + " " + s.name() + ": " + threads + " threads and 1 thread render differently");
                    }
                }
                double spp = (double) r.lastStats().primary() / (w * h), rays = r.lastStats().total() / 1e6;
                double processMs = wholeProcess(jar, e.getValue(), w, h, s, img, out.resolve("process.png"));
                Row row = new Row(name, s, best, bestCpu, processMs, spp, rays, ImageError.of(img, truth));
                rows.add(row);
                System.out.println(format(row));
                if (name.equals("3s-with-checks") && (s.name().equals("uniform 1") || s.name().equals("adaptive 64 T2"))) {
                    PngWriter.write(img, Files.newOutputStream(out.resolve(name + "-" + s.name().replace(' ', '-') + ".png")));
                }
            }
        }
        Path csv = out.resolve("accuracy.csv");
        writeCsv(rows, csv, w, h);
        Files.createDirectories(docs.resolve("images"));
        Files.copy(csv, docs.resolve("accuracy.csv"), StandardCopyOption.REPLACE_EXISTING);
        for (String name : suite.keySet()) {
            Path png = docs.resolve("images").resolve("accuracy-" + name + ".png");
            AccuracyPlot.draw(name, w, h, rows.stream().filter(r -> r.scene().equals(name)).toList(), png);
        }
        System.out.println();
        System.out.println(Targets.summary(rows));
        System.out.printf(Locale.ROOT, "wrote %s, %s and %d plots in %s; benchmark took %.1f s%n", csv, docs.resolve("accuracy.csv"),
                suite.size(), docs.resolve("images"), (System.nanoTime() - start) / 1e9);
    }

    /** The reference scenes (when the folder is there) and the generated ones, written to {@code dir}. */
    static Map<String, Path> suite(Path reference, Path dir) throws IOException {
        Map<String, Path> suite = new LinkedHashMap<>();
        if (Files.isDirectory(reference)) {
            try (Stream<Path> files = Files.list(reference)) {
                files.filter(f -> f.toString().endsWith(".rts")).sorted()
                        .forEach(f -> suite.put(f.getFileName().toString().replaceFirst("\\.rts$", ""), f));
            }
        } else {
            System.out.println("(no reference scenes at " + reference + "; running the generated scenes only)");
        }
        for (Map.Entry<String, String> g : Map.of("thin", BenchScenes.thin(), "mirrors", BenchScenes.mirrors(),
                "mesh", BenchScenes.mesh(100, 100)).entrySet().stream().sorted(Map.Entry.comparingByKey()).toList()) {
            Path f = dir.resolve(g.getKey() + ".rts");
            Files.writeString(f, g.getValue(), StandardCharsets.UTF_8);
            suite.put(g.getKey(), f);
        }
        return suite;
    }

    /** The 1024-spp render, from the cache when a render of the same scene text and size is there. */
    static Image truth(Scene scene, String text, RenderOptions base, Path dir, String name) throws IOException {
        String key = String.format("%s-%dx%d-%dspp-%08x.png", name, base.width(), base.height(), TRUTH_SPP, text.hashCode());
        Path f = dir.resolve(key);
        if (Files.exists(f)) {
            BufferedImage b = ImageIO.read(f.toFile());
            int[] rgb = b.getRGB(0, 0, b.getWidth(), b.getHeight(), null, 0, b.getWidth());
            for (int i = 0; i < rgb.length; i++) rgb[i] &= 0xFFFFFF;
            // warm the JIT up as the truth render would have
            new Renderer(scene, base.withSamples(16)).render(scene.camera());
            return new Image(b.getWidth(), b.getHeight(), rgb);
        }
        long t0 = System.nanoTime();
        Image truth = new Renderer(scene, base.withSamples(TRUTH_SPP)).render(scene.camera());
        try (var os = Files.newOutputStream(f)) {
            PngWriter.write(truth, os);
        }
        System.out.printf(Locale.ROOT, "  %s: ground truth rendered in %.1f s -> %s%n", name, (System.nanoTime() - t0) / 1e9, f);
        return truth;
    }

    /** Wall time of {@code java -jar rt.jar ...} for the setting; checks its image is the in-process one. */
    static double wholeProcess(Path jar, Path scene, int w, int h, Setting s, Image expected, Path png) throws Exception {
        List<String> cmd = new ArrayList<>(List.of("java", "-jar", jar.toString(), "--size", w + "x" + h));
        cmd.addAll(s.cliArgs());
        cmd.addAll(List.of("-o", png.toString(), scene.toString()));
        long t0 = System.nanoTime();
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        int status = p.waitFor();
        double ms = (System.nanoTime() - t0) / 1e6;
        if (status != 0) throw new IllegalStateException(String.join(" ", cmd) + " exited " + status);
        BufferedImage b = ImageIO.read(png.toFile());
        int[] rgb = b.getRGB(0, 0, w, h, null, 0, w);
        for (int i = 0; i < rgb.length; i++) {
            if ((rgb[i] & 0xFFFFFF) != expected.rgb()[i]) throw new IllegalStateException(String.join(" ", cmd) + ": image differs from the in-process render");
        }
        return ms;
    }

    static String format(Row r) {
        return String.format(Locale.ROOT, "%-20s %-15s %8.1f %8.1f %8.1f %7.2f %7.2f %8.3f %4d %7.2f",
                r.scene(), r.setting().name(), r.wallMs(), r.renderMs(), r.processMs(), r.samplesPerPixel(), r.megaRays(), r.error().rmse(),
                r.error().largest(), r.error().percentOver1());
    }

    static void writeCsv(List<Row> rows, Path csv, int w, int h) throws IOException {
        try (PrintStream p = new PrintStream(Files.newOutputStream(csv), true, StandardCharsets.UTF_8)) {
            p.println("scene,size,setting,max_spp,adaptive,threshold,render_wall_ms_best_2threads,render_cpu_ms_best_1thread,process_ms,mean_spp,mrays,rmse_levels,max_diff_levels,pct_over_1_level");
            for (Row r : rows) {
                p.printf(Locale.ROOT, "%s,%dx%d,%s,%d,%b,%s,%.2f,%.2f,%.1f,%.3f,%.4f,%.4f,%d,%.3f%n", r.scene(), w, h, r.setting().name(),
                        r.setting().spp(), r.setting().adaptive(), r.setting().adaptive() ? fmt(r.setting().threshold()) : "",
                        r.wallMs(), r.renderMs(), r.processMs(), r.samplesPerPixel(), r.megaRays(), r.error().rmse(), r.error().largest(),
                        r.error().percentOver1());
            }
        }
    }

    static String fmt(double d) { return d == Math.rint(d) ? Long.toString((long) d) : Double.toString(d); }
}
