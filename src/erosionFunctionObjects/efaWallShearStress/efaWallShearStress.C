/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | efaDemFoam: CFD-DEM of the Erosion Function
   \\    /   O peration     | Apparatus, built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of efaDemFoam, distributed under the terms of the GNU
    General Public License version 3 or later (see LICENSE), as OpenFOAM.

\*---------------------------------------------------------------------------*/

#include "efaWallShearStress.H"
#include "moodyChart.H"
#include "wallLaw.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "turbulentTransportModel.H"
#include "wallPolyPatch.H"
#include "IOdictionary.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(efaWallShearStress, 0);
    addToRunTimeSelectionTable(functionObject, efaWallShearStress, dictionary);
}
}


const Foam::Enum
<
    Foam::functionObjects::efaWallShearStress::appliedType
>
Foam::functionObjects::efaWallShearStress::appliedTypeNames
({
    { appliedType::moody, "moody" },
    { appliedType::field, "field" },
    { appliedType::wallLaw, "wallLaw" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::functionObjects::efaWallShearStress::wettedPerimeter
(
    const label patchi
) const
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const polyPatch& pp = pbm[patchi];
    const labelList& meshEdges = pp.meshEdges();
    const edgeList& edges = pp.edges();
    const pointField& localPoints = pp.localPoints();
    const labelListList& edgeFaces = mesh_.edgeFaces();

    // A boundary edge of the (local) patch is on the wetted perimeter if
    // a face of a wall patch uses it too; edges at processor cuts are not.
    // Each such edge belongs to one patch face, hence to one processor.
    scalar perimeter = 0;
    for (label edgei = pp.nInternalEdges(); edgei < pp.nEdges(); ++edgei)
    {
        for (const label facei : edgeFaces[meshEdges[edgei]])
        {
            if (mesh_.isInternalFace(facei))
            {
                continue;
            }
            const label otherPatchi = pbm.whichPatch(facei);
            if (otherPatchi != patchi && isA<wallPolyPatch>(pbm[otherPatchi]))
            {
                perimeter += edges[edgei].mag(localPoints);
                break;
            }
        }
    }

    return returnReduce(perimeter, sumOp<scalar>());
}


Foam::scalar Foam::functionObjects::efaWallShearStress::appliedShearStress
(
    const label i
) const
{
    switch (applied_)
    {
        case appliedType::field:
            return tauField_[i];
        case appliedType::wallLaw:
            return tauWallLaw_[i];
        case appliedType::moody:
            break;
    }
    return tauMoody_;
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::efaWallShearStress::writeFileHeader
(
    Ostream& os
) const
{
    writeHeader(os, "EFA wall shear stress: field, Moody chart, wall law [Pa]");
    writeHeaderValue(os, "inletPatch", mesh_.boundary()[inletPatchID_].name());
    writeHeaderValue(os, "inletArea [m2]", inletArea_);
    writeHeaderValue(os, "rho [kg/m3]", rho_);
    writeHeaderValue(os, "roughness [m]", roughness_);
    writeHeaderValue(os, "kappa [-]", kappa_);
    writeHeaderValue(os, "E [-]", E_);
    writeHeaderValue
    (
        os,
        "appliedShearStress",
        appliedTypeNames[applied_]
    );
    writeCommented(os, "Time [s]");
    writeTabbed(os, "patch");
    writeTabbed(os, "v [m/s]");
    writeTabbed(os, "D_h [m]");
    writeTabbed(os, "Re [-]");
    writeTabbed(os, "f [-]");
    writeTabbed(os, "tauField [Pa]");
    writeTabbed(os, "tauFieldAvgX [Pa]");
    writeTabbed(os, "tauFieldAvgY [Pa]");
    writeTabbed(os, "tauFieldAvgZ [Pa]");
    writeTabbed(os, "tauMoody [Pa]");
    writeTabbed(os, "tauWallLaw [Pa]");
    writeTabbed(os, "tauField/tauMoody [-]");
    writeTabbed(os, "tauWallLaw/tauMoody [-]");
    writeTabbed(os, "tauApplied [Pa]");
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::efaWallShearStress::efaWallShearStress
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    patchIDs_(),
    inletPatchID_(-1),
    hydraulicDiameter_(0),
    inletArea_(0),
    roughness_(0),
    rho_(0),
    kappa_(wallLaw::kappaDefault),
    E_(wallLaw::EDefault),
    applied_(appliedType::moody),
    meanVelocity_(0),
    reynoldsNumber_(0),
    frictionFactor_(0),
    tauMoody_(0),
    tauField_(),
    tauFieldAvg_(),
    tauWallLaw_()
{
    read(dict);

    writeFileHeader(file());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::efaWallShearStress::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    // Wall patches
    const wordReList patchNames(dict.get<wordReList>("patches"));
    patchIDs_ = pbm.patchSet(patchNames, false).sortedToc();
    if (patchIDs_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "entry 'patches' " << patchNames << " matches no patch;"
            << " the patches are " << pbm.names() << exit(FatalIOError);
    }
    for (const label patchi : patchIDs_)
    {
        if (!isA<wallPolyPatch>(pbm[patchi]))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'patches': patch " << pbm[patchi].name()
                << " is of type " << pbm[patchi].type()
                << ", not a wall" << exit(FatalIOError);
        }
    }

    // Inlet: flux and area give v, area and wetted perimeter give D_h
    const word inletName(dict.getOrDefault<word>("inletPatch", "inlet"));
    inletPatchID_ = pbm.findPatchID(inletName);
    if (inletPatchID_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'inletPatch': no patch " << inletName
            << "; the patches are " << pbm.names() << exit(FatalIOError);
    }
    inletArea_ = gSum(mesh_.magSf().boundaryField()[inletPatchID_]);
    if (inletArea_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'inletPatch': patch " << inletName
            << " has no area" << exit(FatalIOError);
    }

    const auto positive = [](const scalar x) { return x > 0; };

    if (dict.found("hydraulicDiameter"))
    {
        hydraulicDiameter_ =
            dict.getCheck<scalar>("hydraulicDiameter", positive);
    }
    else
    {
        const scalar perimeter = wettedPerimeter(inletPatchID_);
        if (perimeter <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "entry 'inletPatch': patch " << inletName
                << " shares no edge with a wall patch, so it has no wetted"
                << " perimeter: give the entry 'hydraulicDiameter'"
                << exit(FatalIOError);
        }
        hydraulicDiameter_ =
            moodyChart::hydraulicDiameter(inletArea_, perimeter);
    }

    roughness_ =
        dict.getCheckOrDefault<scalar>
        (
            "roughness",
            0,
            [](const scalar x) { return x >= 0; }
        );

    kappa_ = dict.getCheckOrDefault<scalar>
    (
        "kappa", wallLaw::kappaDefault, positive
    );
    E_ = dict.getCheckOrDefault<scalar>
    (
        "E", wallLaw::EDefault, [](const scalar x) { return x > 1; }
    );

    applied_ = appliedType::moody;
    if (dict.found("appliedShearStress"))
    {
        const word choice(dict.get<word>("appliedShearStress"));
        if (!appliedTypeNames.found(choice))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'appliedShearStress': " << choice
                << " is not one of " << flatOutput(appliedTypeNames.toc())
                << exit(FatalIOError);
        }
        applied_ = appliedTypeNames[choice];
    }

    // Density: the entry, else constant/transportProperties
    if (dict.found("rho"))
    {
        rho_ = dict.getCheck<scalar>("rho", positive);
    }
    else
    {
        const word tpName("transportProperties");
        const IOdictionary* tpPtr = mesh_.findObject<IOdictionary>(tpName);
        autoPtr<IOdictionary> readPtr;
        if (!tpPtr)
        {
            readPtr.reset
            (
                new IOdictionary
                (
                    IOobject
                    (
                        tpName,
                        mesh_.time().constant(),
                        mesh_,
                        IOobject::MUST_READ,
                        IOobject::NO_WRITE,
                        false
                    )
                )
            );
            tpPtr = readPtr.get();
        }
        rho_ = dimensionedScalar("rho", dimDensity, *tpPtr).value();
        if (rho_ <= 0)
        {
            FatalIOErrorInFunction(*tpPtr)
                << "entry 'rho' must be positive, not " << rho_
                << exit(FatalIOError);
        }
    }

    tauField_.setSize(patchIDs_.size(), 0);
    tauFieldAvg_.setSize(patchIDs_.size(), Zero);
    tauWallLaw_.setSize(patchIDs_.size(), 0);

    wordList names(patchIDs_.size());
    forAll(patchIDs_, i)
    {
        names[i] = pbm[patchIDs_[i]].name();
    }

    Info<< type() << " " << name() << ":" << nl
        << "    patches            " << flatOutput(names) << nl
        << "    inlet              " << inletName << ", area "
        << inletArea_ << " m2" << nl
        << "    hydraulic diameter " << hydraulicDiameter_ << " m" << nl
        << "    roughness          " << roughness_ << " m" << nl
        << "    rho                " << rho_ << " kg/m3" << nl
        << "    applied stress     " << appliedTypeNames[applied_] << nl
        << endl;

    return true;
}


bool Foam::functionObjects::efaWallShearStress::execute()
{
    typedef incompressible::turbulenceModel turbType;

    const turbType* modelPtr =
        findObject<turbType>(turbulenceModel::propertiesName);

    if (!modelPtr)
    {
        FatalErrorInFunction
            << "Unable to find an incompressible turbulence model in the"
            << " database" << exit(FatalError);
    }
    const turbType& model = *modelPtr;

    const volVectorField& U = model.U();
    const tmp<volScalarField> tnu(model.nu());
    const volScalarField& nu = tnu();

    // Moody chart from the inlet flux
    {
        const tmp<surfaceScalarField> tphi(model.phi());
        const scalarField& phip = tphi().boundaryField()[inletPatchID_];
        const scalarField& magSfp =
            mesh_.magSf().boundaryField()[inletPatchID_];
        const scalarField& nup = nu.boundaryField()[inletPatchID_];

        meanVelocity_ = mag(gSum(phip))/inletArea_;
        const scalar nuInlet = gSum(magSfp*nup)/inletArea_;
        reynoldsNumber_ = meanVelocity_*hydraulicDiameter_/nuInlet;
        frictionFactor_ =
            reynoldsNumber_ > 0
          ? moodyChart::frictionFactor
            (
                reynoldsNumber_,
                roughness_/hydraulicDiameter_
            )
          : 0;
        tauMoody_ =
            moodyChart::wallShearStress
            (
                meanVelocity_,
                hydraulicDiameter_,
                roughness_,
                nuInlet,
                rho_
            );
    }

    // Field: as OpenFOAM's wallShearStress, tau_w = -n & devReff
    const tmp<volSymmTensorField> tReff(model.devReff());
    const volSymmTensorField& Reff = tReff();

    forAll(patchIDs_, i)
    {
        const label patchi = patchIDs_[i];
        const fvPatch& fvp = mesh_.boundary()[patchi];

        const vectorField& Sfp = mesh_.Sf().boundaryField()[patchi];
        const scalarField& magSfp = mesh_.magSf().boundaryField()[patchi];
        const symmTensorField& Reffp = Reff.boundaryField()[patchi];

        const vectorField ssp(rho_*((-Sfp/magSfp) & Reffp));

        const scalar area = gSum(magSfp);
        tauField_[i] = gSum(magSfp*mag(ssp))/area;
        tauFieldAvg_[i] = gSum(magSfp*ssp)/area;

        // Wall law from the tangential velocity at the cell centres
        const vectorField nf(fvp.nf());
        const vectorField dU
        (
            U.boundaryField()[patchi].patchInternalField()
          - U.boundaryField()[patchi]
        );
        const scalarField magUt(mag(dU - nf*(nf & dU)));
        const scalarField& y = model.y()[patchi];
        const scalarField& nuw = nu.boundaryField()[patchi];

        scalarField tauw(fvp.size());
        forAll(tauw, facei)
        {
            const scalar uTau =
                wallLaw::frictionVelocity
                (
                    magUt[facei],
                    y[facei],
                    nuw[facei],
                    roughness_,
                    kappa_,
                    E_
                );
            tauw[facei] = rho_*sqr(uTau);
        }
        tauWallLaw_[i] = gSum(magSfp*tauw)/area;

        setResult(fvp.name() + ":appliedShearStress", appliedShearStress(i));
    }

    return true;
}


bool Foam::functionObjects::efaWallShearStress::write()
{
    Log << type() << " " << name() << " write:" << nl
        << "    v = " << meanVelocity_ << " m/s, Re = " << reynoldsNumber_
        << ", f = " << frictionFactor_ << ", tauMoody = " << tauMoody_
        << " Pa" << nl;

    forAll(patchIDs_, i)
    {
        const word& patchName = mesh_.boundary()[patchIDs_[i]].name();
        const scalar fieldRatio =
            tauMoody_ > 0 ? tauField_[i]/tauMoody_ : 0;
        const scalar wallLawRatio =
            tauMoody_ > 0 ? tauWallLaw_[i]/tauMoody_ : 0;

        if (Pstream::master())
        {
            writeCurrentTime(file());

            file()
                << token::TAB << patchName
                << token::TAB << meanVelocity_
                << token::TAB << hydraulicDiameter_
                << token::TAB << reynoldsNumber_
                << token::TAB << frictionFactor_
                << token::TAB << tauField_[i]
                << token::TAB << tauFieldAvg_[i].x()
                << token::TAB << tauFieldAvg_[i].y()
                << token::TAB << tauFieldAvg_[i].z()
                << token::TAB << tauMoody_
                << token::TAB << tauWallLaw_[i]
                << token::TAB << fieldRatio
                << token::TAB << wallLawRatio
                << token::TAB << appliedShearStress(i)
                << endl;
        }

        Log << "    " << patchName << ": field " << tauField_[i]
            << " Pa, wall law " << tauWallLaw_[i] << " Pa, applied ("
            << appliedTypeNames[applied_] << ") " << appliedShearStress(i)
            << " Pa" << endl;
    }

    Log << endl;

    return true;
}


// ************************************************************************* //
