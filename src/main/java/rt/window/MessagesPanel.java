package rt.window;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.Toolkit;
import java.awt.datatransfer.StringSelection;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.DefaultListCellRenderer;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTextArea;
import javax.swing.ListSelectionModel;
import rt.parse.Diagnostic.Severity;

/**
 * The scene's warnings and errors under the picture, one per row as standard error has them
 * ({@code FILE:LINE: severity: text}, cut to the window's width; the tooltip has it whole),
 * under a line that says, for a save that is not shown, why. Clicking a message copies its
 * {@code FILE:LINE} to the clipboard and shows the whole message and the text of its line
 * below the list. Never takes the keyboard focus: the keys stay the view's.
 */
final class MessagesPanel extends JPanel {
    static final int MAX_VISIBLE_ROWS = 6;
    private static final int DETAIL_ROWS = 3;
    private static final Color ERROR_COLOUR = new Color(0xB0, 0x00, 0x20), WARNING_COLOUR = new Color(0x8A, 0x5A, 0x00);

    private final JLabel summary = new JLabel();
    private final JList<Message> list = new JList<>() {
        // rows as wide as the panel, so a long message is cut ("...") rather than scrolled sideways
        @Override public boolean getScrollableTracksViewportWidth() { return true; }

        @Override public String getToolTipText(MouseEvent e) {
            int i = locationToIndex(e.getPoint());
            return i < 0 ? null : getModel().getElementAt(i).text();
        }
    };
    private final JScrollPane scroll = new JScrollPane(list, JScrollPane.VERTICAL_SCROLLBAR_AS_NEEDED,
            JScrollPane.HORIZONTAL_SCROLLBAR_NEVER);
    /** The chosen message whole, and its line; a fixed height, so a click never changes the window's layout. */
    private final JTextArea detail = new JTextArea(DETAIL_ROWS, 0) {
        @Override public Dimension getPreferredSize() {
            java.awt.Insets in = getInsets();
            return new Dimension(0, DETAIL_ROWS * getRowHeight() + in.top + in.bottom);
        }
    };

    MessagesPanel() {
        super(new BorderLayout());
        setBorder(BorderFactory.createCompoundBorder(BorderFactory.createMatteBorder(1, 0, 0, 0, Color.GRAY),
                BorderFactory.createEmptyBorder(2, 4, 2, 4)));
        list.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 12));
        list.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        list.setFocusable(false);
        list.setFixedCellHeight(list.getFontMetrics(list.getFont()).getHeight() + 2); // no pass over every row to size them
        list.setCellRenderer(new DefaultListCellRenderer() {
            @Override
            public Component getListCellRendererComponent(JList<?> l, Object value, int index, boolean selected, boolean focus) {
                Message m = (Message) value;
                super.getListCellRendererComponent(l, m.text(), index, selected, false);
                if (!selected) setForeground(m.severity() == Severity.ERROR ? ERROR_COLOUR : WARNING_COLOUR);
                return this;
            }
        });
        list.addMouseListener(new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                int i = list.locationToIndex(e.getPoint());
                if (i >= 0 && list.getCellBounds(i, i).contains(e.getPoint())) choose(i);
            }
        });
        javax.swing.ToolTipManager.sharedInstance().registerComponent(list);
        detail.setEditable(false);
        detail.setFocusable(false);
        detail.setLineWrap(true);
        detail.setWrapStyleWord(true);
        detail.setOpaque(false);
        detail.setFont(list.getFont());
        add(summary, BorderLayout.NORTH);
        add(scroll, BorderLayout.CENTER);
        add(detail, BorderLayout.SOUTH);
    }

    /** Lists {@code r}'s messages; {@code notShown} is why the picture is not of it, or null when it is. */
    void show(Reading r, String notShown) {
        List<Message> m = r.messages();
        list.setListData(m.toArray(new Message[0]));
        list.setVisibleRowCount(Math.max(1, Math.min(m.size(), MAX_VISIBLE_ROWS)));
        summary.setText(notShown == null ? "Shown, with " + r.counts() + ":" : "This save is not shown: " + notShown + ".");
        summary.setForeground(notShown == null ? Color.DARK_GRAY : ERROR_COLOUR);
        detail.setText("Click a message to copy its place (FILE:LINE) and see it whole with its line.");
        revalidate();
    }

    /** Copies the message's {@code FILE:LINE} to the clipboard and shows it whole with its line. */
    void choose(int index) {
        Message m = list.getModel().getElementAt(index);
        list.setSelectedIndex(index);
        String copied;
        try {
            Toolkit.getDefaultToolkit().getSystemClipboard().setContents(new StringSelection(m.location()), null);
            copied = "copied " + m.location();
        } catch (IllegalStateException | SecurityException e) { // clipboard busy or not ours
            copied = "could not copy " + m.location() + ": " + e.getMessage();
        }
        detail.setText(m.text() + "\n" + (m.sourceLine().isEmpty() ? "" : "line: " + m.sourceLine() + "   ") + "(" + copied + ")");
    }

    /** The messages' height, but no width of their own: a long message is cut rather than widen the window. */
    @Override
    public Dimension getPreferredSize() {
        return new Dimension(0, super.getPreferredSize().height);
    }

    String summaryText() { return summary.getText(); }

    String detailText() { return detail.getText(); }

    int rowCount() { return list.getModel().getSize(); }

    JList<Message> messageList() { return list; }
}
