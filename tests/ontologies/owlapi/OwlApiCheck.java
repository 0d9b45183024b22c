import java.io.File;
import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.model.*;
import org.semanticweb.owlapi.profiles.*;
import org.semanticweb.owlapi.util.SimpleIRIMapper;

/**
 * Load ontologies with the OWL API (the parser Protégé uses) and check the OWL 2 DL profile.
 *
 * <p>Usage: {@code java OwlApiCheck TBOX [FILE ...]}: the TBox IRI is mapped to TBOX (as the catalog
 * does in Protégé); every file is loaded and checked. Exit code 0 when all are in OWL 2 DL.
 */
public class OwlApiCheck {
    public static void main(String[] args) throws Exception {
        OWLOntologyManager manager = OWLManager.createOWLOntologyManager();
        File tbox = new File(args[0]);
        IRI tboxIri = IRI.create("https://soho-cell.org/ontologies/soho");
        manager.addIRIMapper(new SimpleIRIMapper(tboxIri, IRI.create(tbox)));
        int violations = 0;
        for (String path : args) {
            OWLOntology onto = manager.loadOntologyFromOntologyDocument(new File(path));
            OWLProfileReport report = new OWL2DLProfile().checkOntology(onto);
            System.out.println(path + " axioms=" + onto.getAxiomCount()
                + " individuals=" + onto.getIndividualsInSignature().size()
                + " imports=" + onto.getDirectImports().size()
                + " dl=" + report.isInProfile());
            for (OWLProfileViolation v : report.getViolations()) {
                System.out.println("  violation: " + v);
                violations++;
            }
        }
        System.exit(violations == 0 ? 0 : 1);
    }
}
