<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<catalog prefer="public" xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
    <group id="hostile inputs" prefer="public" xml:base="">
        <uri id="soho-cell TBox" name="https://soho-cell.org/ontologies/soho" uri="../../../ontologies/soho.owl"/>
        <uri id="soho-cell TBox 0.1.0" name="https://soho-cell.org/ontologies/soho/0.1.0" uri="../../../ontologies/soho.owl"/>
    </group>
</catalog>
