"""Which XML attributes of a node BT.CPP 4.8.2 ignores (so smtbt ignores them too).

``XMLParser::PImpl::createNodeFromXML`` (``src/xml_parsing.cpp``) sorts each attribute of a
node element by its name, with ``IsAllowedPortName`` and ``IsReservedAttribute``
(``src/basic_types.cpp``):

* a *port*: the name is not empty, its first character is a letter (``std::isalpha``, in the
  C locale: an ASCII letter) and it is not reserved. A port the node's manifest lacks is an
  error ("a port with name [X] is found in the XML ... but not in the providedPorts()");
* *reserved*: ``name``, ``ID``, ``_autoremap`` (read by a ``<SubTree>`` only) and the
  pre- and post-condition scripts (``PreCondNames`` ``_failureIf _successIf _skipIf _while``,
  ``PostCondNames`` ``_onHalted _onFailure _onSuccess _post``, ``tree_node.h``), which the
  node runs;
* everything else goes to ``NodeConfig::other_attributes``, which no built-in node reads: the
  node does what it does without it. That is every name that does not start with a letter and
  is not reserved: what editors add, such as Groot2's ``_collapsed``, ``_description``,
  ``_uid``, ``_fullpath``, MoveIt Pro's ``_favorite``. ``SubTree`` skips the same names
  (``if(!IsAllowedPortName(attr->Name())) continue;`` in ``recursivelyCreateSubtree``).

So the ignored set is a rule on the name, not a list: :func:`btcpp_ignores`.
"""

from __future__ import annotations

__all__ = ["PRE_CONDITIONS", "POST_CONDITIONS", "RESERVED_ATTRIBUTES", "btcpp_ignores",
           "is_port_name"]

PRE_CONDITIONS = ("_failureIf", "_successIf", "_skipIf", "_while")
POST_CONDITIONS = ("_onHalted", "_onFailure", "_onSuccess", "_post")
RESERVED_ATTRIBUTES = frozenset(("name", "ID", "_autoremap") + PRE_CONDITIONS + POST_CONDITIONS)


def is_port_name(attr: str) -> bool:
    """BT.CPP's ``IsAllowedPortName``: starts with an ASCII letter and is not reserved."""
    return bool(attr) and attr[0].isascii() and attr[0].isalpha() \
        and attr not in RESERVED_ATTRIBUTES


def btcpp_ignores(attr: str) -> bool:
    """Whether BT.CPP 4.8.2 ignores an attribute of this name on a node element (it lands in
    ``other_attributes``): neither a port name nor reserved. ``_autoremap`` outside a
    ``<SubTree>`` is reserved and read by nothing, so it is ignored too."""
    if attr == "_autoremap":
        return True
    return not is_port_name(attr) and attr not in RESERVED_ATTRIBUTES
