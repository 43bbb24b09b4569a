package rt.window;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTextArea;
import rt.explain.ExplanationText;
import rt.explain.PixelExplanation;

/**
 * Beside the picture: the explanation of the pixel last clicked (issue 11), the text that
 * {@code rt --explain X,Y} prints for this view, under a heading that names the pixel, its
 * bytes and the surface its camera ray hit. Never takes the keyboard focus: the keys stay the
 * view's. Its height is the view's; it asks only for its width.
 */
final class ExplainPanel extends JPanel {
    static final int WIDTH = 700;

    private final JLabel heading = new JLabel(" ");
    private final JTextArea text = new JTextArea();
    private PixelExplanation shown; // null while explaining or after a failure

    ExplainPanel(Runnable close) {
        super(new BorderLayout());
        setBorder(BorderFactory.createCompoundBorder(BorderFactory.createMatteBorder(0, 1, 0, 0, Color.GRAY),
                BorderFactory.createEmptyBorder(2, 4, 2, 2)));
        text.setEditable(false);
        text.setFocusable(false);
        text.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 11));
        JScrollPane scroll = new JScrollPane(text);
        scroll.setFocusable(false);
        JButton hide = new JButton("Close");
        hide.setFocusable(false);
        hide.setMargin(new java.awt.Insets(0, 6, 0, 6));
        hide.addActionListener(e -> close.run());
        JPanel top = new JPanel(new BorderLayout());
        top.add(heading, BorderLayout.CENTER);
        top.add(hide, BorderLayout.EAST);
        top.setBorder(BorderFactory.createEmptyBorder(0, 0, 2, 0));
        add(top, BorderLayout.NORTH);
        add(scroll, BorderLayout.CENTER);
    }

    /** Its width only: the layout gives it the view's height, and a long text scrolls. */
    @Override
    public Dimension getPreferredSize() { return new Dimension(WIDTH, 0); }

    /** Pixel (x, y) is being explained (for a view or scene that just changed, or a new click). */
    void working(int x, int y) {
        heading.setText("pixel (" + x + ", " + y + "): explaining...");
        shown = null;
    }

    void show(PixelExplanation e) {
        shown = e;
        heading.setText(headline(e));
        text.setText(ExplanationText.of(e));
        text.setCaretPosition(0);
    }

    void failed(int x, int y, String why) {
        heading.setText("pixel (" + x + ", " + y + "): " + why);
        text.setText("");
        shown = null;
    }

    /** "pixel (80, 60) = (200, 16, 16): ss scene.rts:2", for the heading and the window's title. */
    static String headline(PixelExplanation e) {
        int[] b = e.bytes();
        PixelExplanation.Hit hit = e.samples().get(0).ray().hit();
        String what = hit == null ? "no surface" : hit.surface().type() + " " + hit.surface().line().at();
        return "pixel (" + e.x() + ", " + e.y() + ") = (" + b[0] + ", " + b[1] + ", " + b[2] + "): " + what;
    }

    String heading() { return heading.getText(); }

    /** The explanation on show, or null while one is being made. */
    PixelExplanation shown() { return shown; }

    String explanation() { return text.getText(); }
}
