package org.robograph.nets.xml;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** One parsed element with where it starts: the reader's intermediate tree, before mapping to the model. */
final class XmlNode {
    final String namespace;
    final String name;
    final int line;
    final int column;
    final Map<String, String> attributes = new LinkedHashMap<>();
    /** Attributes with a namespace prefix ({@code xsi:type}); never allowed. */
    final List<String> foreignAttributes = new ArrayList<>();
    final List<XmlNode> children = new ArrayList<>();
    final StringBuilder text = new StringBuilder();
    /** Just after the start tag's {@code >}: where a schema validator reports problems of the element. */
    int tagEndLine;
    int tagEndColumn;

    XmlNode(String namespace, String name, int line, int column) {
        this.namespace = namespace == null ? "" : namespace;
        this.name = name;
        this.line = line;
        this.column = column;
    }

    /** How problems name the element: {@code place 'go'}, {@code arc 'a->t'}, {@code publish}. */
    String describe() {
        String id = attributes.get("id");
        String name = attributes.get("name");
        return switch (this.name) {
            case "place", "transition" -> this.name + (id == null ? "" : " '" + id + "'");
            case "arc" -> "arc" + (id != null ? " '" + id + "'"
                    : attributes.containsKey("from") && attributes.containsKey("to")
                    ? " '" + attributes.get("from") + "->" + attributes.get("to") + "'" : "");
            case "param" -> "parameter" + (name == null ? "" : " '" + name + "'");
            case "var" -> "variable" + (name == null ? "" : " '" + name + "'");
            case "net" -> "net" + (name == null ? "" : " '" + name + "'");
            default -> this.name;
        };
    }

    void visit(java.util.function.Consumer<XmlNode> visitor) {
        visitor.accept(this);
        children.forEach(c -> c.visit(visitor));
    }

    String text() {
        return text.toString();
    }
}
