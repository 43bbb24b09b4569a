package rt.bench;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.knowm.xchart.BitmapEncoder;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.style.Styler;
import org.knowm.xchart.style.markers.SeriesMarkers;
import rt.bench.AccuracyBenchmark.Row;

/** Draws RMSE against render time for one scene, uniform and adaptive settings as two lines (log–log). */
final class AccuracyPlot {
    private AccuracyPlot() {}

    static void draw(String scene, int w, int h, List<Row> rows, Path png) throws IOException {
        XYChart chart = new XYChartBuilder().width(640).height(420)
                .title(scene + " (" + w + "x" + h + "): error against render time")
                .xAxisTitle("render time: CPU ms of a 1-thread render (best of runs)").yAxisTitle("RMSE vs 1024 spp, 8-bit levels").build();
        chart.getStyler().setXAxisLogarithmic(true);
        chart.getStyler().setYAxisLogarithmic(true);
        chart.getStyler().setChartBackgroundColor(java.awt.Color.WHITE);
        chart.getStyler().setToolTipsEnabled(false);
        chart.getStyler().setLegendPosition(Styler.LegendPosition.InsideSW);
        chart.getStyler().setXAxisDecimalPattern("#,##0.#");
        chart.getStyler().setYAxisDecimalPattern("#,##0.##");
        series(chart, "uniform 1/4/16/64 spp", rows.stream().filter(r -> !r.setting().adaptive()).toList(), SeriesMarkers.CIRCLE);
        series(chart, "adaptive max 64, T = 16/8/4/2/1", rows.stream()
                .filter(r -> r.setting().adaptive() && r.setting().spp() == 64).toList(), SeriesMarkers.DIAMOND);
        series(chart, "adaptive max 16, T = 2", rows.stream()
                .filter(r -> r.setting().adaptive() && r.setting().spp() == 16).toList(), SeriesMarkers.SQUARE);
        BitmapEncoder.saveBitmap(chart, png.toString(), BitmapEncoder.BitmapFormat.PNG);
    }

    private static void series(XYChart chart, String name, List<Row> rows, org.knowm.xchart.style.markers.Marker marker) {
        if (rows.isEmpty()) return;
        List<Row> sorted = rows.stream().sorted((a, b) -> Double.compare(a.renderMs(), b.renderMs())).toList();
        // log axes cannot show 0: an exact render is drawn at 0.01 levels
        XYSeries s = chart.addSeries(name, sorted.stream().map(r -> Math.max(0.01, r.renderMs())).toList(),
                sorted.stream().map(r -> Math.max(0.01, r.error().rmse())).toList());
        s.setMarker(marker);
    }
}
