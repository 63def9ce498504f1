package org.robograph.ide.monitor;

import java.io.UncheckedIOException;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;

/**
 * The connect bar's fields (address, name, token) as properties, filled from the remembered settings
 * and remembered again on each connect through a {@link BrokerSettingsStore}.
 */
public final class BrokerSettingsForm {
    private final BrokerSettingsStore store;
    private final StringProperty address = new SimpleStringProperty();
    private final StringProperty name = new SimpleStringProperty();
    private final StringProperty token = new SimpleStringProperty();

    public BrokerSettingsForm(BrokerSettingsStore store) {
        this.store = store;
        BrokerSettings s = store.load().orElse(BrokerSettings.DEFAULTS);
        address.set(s.address());
        name.set(s.name());
        token.set(s.token());
    }

    public StringProperty addressProperty() {
        return address;
    }

    public StringProperty nameProperty() {
        return name;
    }

    public StringProperty tokenProperty() {
        return token;
    }

    /** The fields as they are now, remembered; a store that cannot write throws {@link UncheckedIOException}. */
    public BrokerSettings remember() {
        BrokerSettings s = new BrokerSettings(address.get(), name.get(), token.get());
        store.save(s);
        return s;
    }
}
